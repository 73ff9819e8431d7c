#include "widgets/view3d/vtk_host.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <algorithm>
#include <chrono>
#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include "widgets/view3d/vtk_framebuffer_blit.h"
#include "widgets/view3d/vtk_mouse_bridge.h"

namespace ballcloth::widgets {

namespace {

template <typename F>
void observe(vtkObject* subject, unsigned long event, F f) {
  // The lambda lives in the command's client data for as long as the subject holds the command.
  auto* fn = new F(std::move(f));
  auto cmd = vtkSmartPointer<vtkCallbackCommand>::New();
  cmd->SetClientData(fn);
  cmd->SetCallback([](vtkObject*, unsigned long, void* client, void* callData) {
    (*static_cast<F*>(client))(callData);
  });
  cmd->SetClientDataDeleteCallback([](void* client) { delete static_cast<F*>(client); });
  subject->AddObserver(event, cmd);
}

}  // namespace

void VtkHost::setDefaultSurfaceFormat() {
  QSurfaceFormat fmt;
  fmt.setRenderableType(QSurfaceFormat::OpenGL);
  fmt.setVersion(3, 2);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  fmt.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  fmt.setRedBufferSize(8);
  fmt.setGreenBufferSize(8);
  fmt.setBlueBufferSize(8);
  fmt.setAlphaBufferSize(8);
  fmt.setDepthBufferSize(24);
  fmt.setStencilBufferSize(8);
  fmt.setSamples(0);
  QSurfaceFormat::setDefaultFormat(fmt);
}

VtkHost::VtkHost(QWidget* parent)
    : QOpenGLWidget(parent),
      window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(160, 120);
  window_->SetMultiSamples(0);
  window_->SetOwnContext(false);
  window_->SetFrameBlitModeToNoBlit();
  window_->SetForceMaximumHardwareLineWidth(1);
  // VTK may only draw inside paintGL(), where Qt has made our context current.
  window_->SetReadyForRendering(false);

  // VTK asks to make its context current: use the context directly. QOpenGLWidget::makeCurrent()
  // would rebind the widget's framebuffer behind VTK's state cache (VTK's framebuffers then report
  // incomplete attachments and the view stays black).
  observe(window_, vtkCommand::WindowMakeCurrentEvent, [this](void*) {
    if (QOpenGLContext* ctx = context()) ctx->makeCurrent(ctx->surface());
  });
  observe(window_, vtkCommand::WindowIsCurrentEvent, [this](void* callData) {
    *static_cast<bool*>(callData) =
        context() != nullptr && QOpenGLContext::currentContext() == context();
  });
  observe(window_, vtkCommand::WindowFrameEvent, [](void*) {});

  mouse_ = std::make_unique<VtkMouseBridge>(window_, [this] { update(); });
}

VtkHost::~VtkHost() {
  // Release VTK's GL objects while our context still exists.
  if (context() != nullptr) {
    makeCurrent();
    window_->Finalize();
    doneCurrent();
  }
}

vtkGenericOpenGLRenderWindow* VtkHost::renderWindow() const { return window_; }

void VtkHost::addRenderer(vtkRenderer* renderer) {
  if (renderer->GetLayer() >= window_->GetNumberOfLayers()) {
    window_->SetNumberOfLayers(renderer->GetLayer() + 1);
  }
  window_->AddRenderer(renderer);
}

void VtkHost::initializeGL() {
  window_->SetMapped(true);
  window_->SetIsDirect(true);
  window_->SetSupportsOpenGL(true);
  window_->InitializeFromCurrentContext();
  updateRenderSize();
}

void VtkHost::resizeGL(int, int) { updateRenderSize(); }

QSize VtkHost::renderSize() const {
  const qreal px = devicePixelRatioF() * renderScale_;
  return {std::max(1, static_cast<int>(width() * px)), std::max(1, static_cast<int>(height() * px))};
}

void VtkHost::updateRenderSize() {
  const QSize s = renderSize();
  window_->SetSize(s.width(), s.height());
  mouse_->setSize(s.width(), s.height());
}

void VtkHost::setRenderScale(double scale) {
  renderScale_ = std::clamp(scale, 0.25, 1.0);
  updateRenderSize();
  update();
}

void VtkHost::paintGL() {
  const auto start = std::chrono::steady_clock::now();
  window_->SetReadyForRendering(true);
  window_->Render();
  // Copy VTK's resolved image into the framebuffer Qt composes the widget from.
  const qreal dpr = devicePixelRatioF();
  blitToFramebuffer(window_, defaultFramebufferObject(), static_cast<int>(width() * dpr),
                    static_cast<int>(height() * dpr));
  window_->SetReadyForRendering(false);
  lastFrameMs_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void VtkHost::mousePressEvent(QMouseEvent* event) {
  mouse_->apply(pointerInput(*event, PointerInput::Kind::kPress, pixelsPerPoint()));
}

void VtkHost::mouseReleaseEvent(QMouseEvent* event) {
  mouse_->apply(pointerInput(*event, PointerInput::Kind::kRelease, pixelsPerPoint()));
}

void VtkHost::mouseMoveEvent(QMouseEvent* event) {
  mouse_->apply(pointerInput(*event, PointerInput::Kind::kMove, pixelsPerPoint()));
}

void VtkHost::wheelEvent(QWheelEvent* event) {
  mouse_->apply(pointerInput(*event, pixelsPerPoint()));
  event->accept();
}

}  // namespace ballcloth::widgets
