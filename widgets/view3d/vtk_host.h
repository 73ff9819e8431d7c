// Hosts a VTK render window inside a QOpenGLWidget. Debian's VTK Qt module is built for Qt5, so we
// drive a vtkGenericOpenGLRenderWindow on the widget's own context the way VTK's
// QVTKRenderWindowAdapter does: VTK renders into its own framebuffer, which paintGL() blits into the
// widget's framebuffer. Qt mouse and wheel events are forwarded to a VTK interactor with a
// trackball-camera style (left: orbit, middle or shift+left: pan, right or wheel: zoom).
#pragma once

#include <QOpenGLWidget>
#include <memory>
#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace ballcloth::widgets {

class VtkMouseBridge;

class VtkHost : public QOpenGLWidget {
  Q_OBJECT

 public:
  // Must be called before the QApplication is constructed: OpenGL 3.2 core with a depth buffer,
  // which VTK's OpenGL2 back end needs on every platform (and the only way it works under Xvfb).
  static void setDefaultSurfaceFormat();

  explicit VtkHost(QWidget* parent = nullptr);
  ~VtkHost() override;

  vtkGenericOpenGLRenderWindow* renderWindow() const;
  // Adds a renderer to the window (layered renderers too); the host keeps it alive.
  void addRenderer(vtkRenderer* renderer);

  // Milliseconds spent in the last VTK Render() plus blit, for the status bar and the bench.
  double lastFrameMs() const { return lastFrameMs_; }

  // VTK renders at this fraction of the widget's pixel size (0.25..1) and the blit scales the
  // image up to fill the widget. 1 is full quality; with software OpenGL (Xvfb, llvmpipe) fragment
  // shading dominates the frame time, and 0.5 shades a quarter of the pixels.
  void setRenderScale(double scale);
  double renderScale() const { return renderScale_; }
  // Size of VTK's render window in pixels (the widget's device pixels times renderScale()).
  QSize renderSize() const;

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void updateRenderSize();
  double pixelsPerPoint() const { return devicePixelRatioF() * renderScale_; }

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  std::unique_ptr<VtkMouseBridge> mouse_;
  double lastFrameMs_ = 0.0;
  double renderScale_ = 1.0;
};

}  // namespace ballcloth::widgets
