#include "widgets/vtk_host.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <algorithm>
#include <chrono>
#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderer.h>

#include "widgets/vtk_framebuffer_blit.h"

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
      window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()),
      interactor_(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New()) {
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

  interactor_->SetRenderWindow(window_);
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  interactor_->SetInteractorStyle(style);
  // The style asks for renders while dragging; turn them into Qt repaints.
  interactor_->EnableRenderOff();
  observe(interactor_, vtkCommand::RenderEvent, [this](void*) { update(); });
  interactor_->Initialize();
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
  interactor_->UpdateSize(s.width(), s.height());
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

void VtkHost::setEventPosition(const QPointF& pos, Qt::KeyboardModifiers modifiers) {
  const QPointF p = pos * devicePixelRatioF() * renderScale_;
  interactor_->SetEventInformationFlipY(static_cast<int>(p.x()), static_cast<int>(p.y()),
                                        (modifiers & Qt::ControlModifier) ? 1 : 0,
                                        (modifiers & Qt::ShiftModifier) ? 1 : 0);
}

void VtkHost::forwardMouse(QMouseEvent* event, unsigned long vtkEvent) {
  setEventPosition(event->position(), event->modifiers());
  interactor_->InvokeEvent(vtkEvent, event);
}

void VtkHost::mousePressEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonPressEvent); break;
    case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonPressEvent); break;
    case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonPressEvent); break;
    default: break;
  }
}

void VtkHost::mouseReleaseEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonReleaseEvent); break;
    case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonReleaseEvent); break;
    case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonReleaseEvent); break;
    default: break;
  }
}

void VtkHost::mouseMoveEvent(QMouseEvent* event) { forwardMouse(event, vtkCommand::MouseMoveEvent); }

void VtkHost::wheelEvent(QWheelEvent* event) {
  setEventPosition(event->position(), event->modifiers());
  const int dy = event->angleDelta().y();
  if (dy > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
  if (dy < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
  event->accept();
}

}  // namespace ballcloth::widgets
