// Maps Qt mouse and wheel events onto a VTK interactor with a trackball-camera style (left: orbit,
// middle or shift+left: pan, right or wheel: zoom). The interactor never renders itself: when the
// style wants a new frame it calls requestFrame, and the hosting widget schedules a repaint.
// Shared by both hosts of a VTK scene (VtkHost on a QOpenGLWidget, VtkImageHost on a QImage).
#pragma once

#include <QPointF>
#include <functional>
#include <vtkSmartPointer.h>

class QMouseEvent;
class QWheelEvent;
class vtkGenericRenderWindowInteractor;
class vtkRenderWindow;

namespace ballcloth::widgets {

class VtkMouseBridge {
 public:
  VtkMouseBridge(vtkRenderWindow* window, std::function<void()> requestFrame);
  ~VtkMouseBridge();
  VtkMouseBridge(const VtkMouseBridge&) = delete;
  VtkMouseBridge& operator=(const VtkMouseBridge&) = delete;

  // Size of the render window in pixels, for VTK's flipped y.
  void setSize(int width, int height);
  // Event positions are in widget coordinates; pixelsPerPoint converts them to render pixels.
  void press(QMouseEvent* event, double pixelsPerPoint);
  void release(QMouseEvent* event, double pixelsPerPoint);
  void move(QMouseEvent* event, double pixelsPerPoint);
  void wheel(QWheelEvent* event, double pixelsPerPoint);

 private:
  void setPosition(const QPointF& pos, int modifiers, double pixelsPerPoint);
  void button(QMouseEvent* event, double pixelsPerPoint, bool pressed);

  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
};

}  // namespace ballcloth::widgets
