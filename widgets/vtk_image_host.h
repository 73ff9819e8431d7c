// Hosts a VTK scene in a plain (raster) QWidget: VTK renders into its own offscreen window, the
// image is read back and painted with QPainter. The alternative to VtkHost for software OpenGL
// (Xvfb, llvmpipe, remote desktops): a window holding any QOpenGLWidget is composited through
// OpenGL on every repaint, which there costs ~30 ms of CPU per 1280x800 frame before VTK draws
// anything (measured with an empty QOpenGLWidget), while a raster window costs ~0.5 ms.
#pragma once

#include <QImage>
#include <QWidget>
#include <memory>
#include <vtkSmartPointer.h>

class vtkRenderWindow;
class vtkRenderer;

namespace ballcloth::widgets {

class VtkMouseBridge;

class VtkImageHost : public QWidget {
  Q_OBJECT

 public:
  explicit VtkImageHost(QWidget* parent = nullptr);
  ~VtkImageHost() override;

  vtkRenderWindow* renderWindow() const;
  void addRenderer(vtkRenderer* renderer);

  // Milliseconds of the last VTK Render() plus read-back.
  double lastFrameMs() const { return lastFrameMs_; }
  // As VtkHost::setRenderScale: VTK renders at this fraction of the widget's pixels (0.25..1).
  void setRenderScale(double scale);
  double renderScale() const { return renderScale_; }
  QSize renderSize() const;
  // Renders now and returns the image at the widget's size in device pixels.
  QImage grabFramebuffer();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  QImage renderImage();
  double pixelsPerPoint() const { return devicePixelRatioF() * renderScale_; }

  vtkSmartPointer<vtkRenderWindow> window_;
  std::unique_ptr<VtkMouseBridge> mouse_;
  double lastFrameMs_ = 0.0;
  double renderScale_ = 1.0;
};

}  // namespace ballcloth::widgets
