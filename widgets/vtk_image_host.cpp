#include "widgets/vtk_image_host.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <chrono>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include "widgets/vtk_mouse_bridge.h"

namespace ballcloth::widgets {

VtkImageHost::VtkImageHost(QWidget* parent)
    : QWidget(parent), window_(vtkSmartPointer<vtkRenderWindow>::New()) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(160, 120);
  setAttribute(Qt::WA_OpaquePaintEvent);
  window_->SetOffScreenRendering(1);
  window_->SetMultiSamples(0);
  window_->SetSize(std::max(1, width()), std::max(1, height()));
  mouse_ = std::make_unique<VtkMouseBridge>(window_, [this] { update(); });
}

VtkImageHost::~VtkImageHost() { window_->Finalize(); }

vtkRenderWindow* VtkImageHost::renderWindow() const { return window_; }

void VtkImageHost::addRenderer(vtkRenderer* renderer) {
  if (renderer->GetLayer() >= window_->GetNumberOfLayers()) {
    window_->SetNumberOfLayers(renderer->GetLayer() + 1);
  }
  window_->AddRenderer(renderer);
}

QSize VtkImageHost::renderSize() const {
  const qreal px = pixelsPerPoint();
  return {std::max(1, static_cast<int>(width() * px)), std::max(1, static_cast<int>(height() * px))};
}

void VtkImageHost::setRenderScale(double scale) {
  renderScale_ = std::clamp(scale, 0.25, 1.0);
  update();
}

QImage VtkImageHost::renderImage() {
  const auto start = std::chrono::steady_clock::now();
  const QSize s = renderSize();
  window_->SetSize(s.width(), s.height());
  mouse_->setSize(s.width(), s.height());
  window_->Render();
  auto pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
  window_->GetRGBACharPixelData(0, 0, s.width() - 1, s.height() - 1, 0, pixels);
  // VTK's rows run bottom-up; RGBX ignores the alpha VTK leaves in the background.
  const QImage image =
      QImage(pixels->GetPointer(0), s.width(), s.height(), 4 * s.width(), QImage::Format_RGBX8888)
          .mirrored();
  lastFrameMs_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return image;
}

QImage VtkImageHost::grabFramebuffer() {
  const qreal dpr = devicePixelRatioF();
  const QSize full(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
  QImage image = renderImage();
  if (image.size() != full) image = image.scaled(full, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  return image;
}

void VtkImageHost::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::SmoothPixmapTransform, renderScale_ < 1.0);
  p.drawImage(rect(), renderImage());
}

void VtkImageHost::mousePressEvent(QMouseEvent* event) { mouse_->press(event, pixelsPerPoint()); }

void VtkImageHost::mouseReleaseEvent(QMouseEvent* event) {
  mouse_->release(event, pixelsPerPoint());
}

void VtkImageHost::mouseMoveEvent(QMouseEvent* event) { mouse_->move(event, pixelsPerPoint()); }

void VtkImageHost::wheelEvent(QWheelEvent* event) { mouse_->wheel(event, pixelsPerPoint()); }

}  // namespace ballcloth::widgets
