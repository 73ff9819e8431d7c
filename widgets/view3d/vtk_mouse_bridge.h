// Maps pointer input onto a VTK interactor with a trackball-camera style (left: orbit, middle or
// shift+left: pan, right or wheel: zoom). The interactor never renders itself: when the style wants
// a new frame it calls requestFrame, and the host schedules one.
// Qt events are first copied into PointerInput (pointerInput()), a plain value that can cross to the
// thread that owns the VTK objects (VtkThreadHost).
#pragma once

#include <QPointF>
#include <functional>
#include <vtkSmartPointer.h>

class QMouseEvent;
class QWheelEvent;
class vtkGenericRenderWindowInteractor;
class vtkRenderWindow;

namespace ballcloth::widgets {

struct PointerInput {
  enum class Kind { kPress, kRelease, kMove, kWheel };
  enum class Button { kNone, kLeft, kMiddle, kRight };
  Kind kind = Kind::kMove;
  Button button = Button::kNone;
  QPointF renderPos;  // in render-window pixels, origin top-left
  bool control = false;
  bool shift = false;
  int wheelSteps = 0;  // > 0 forward (zoom in), < 0 backward
};

// pixelsPerPoint converts widget coordinates into render-window pixels.
PointerInput pointerInput(const QMouseEvent& event, PointerInput::Kind kind, double pixelsPerPoint);
PointerInput pointerInput(const QWheelEvent& event, double pixelsPerPoint);

class VtkMouseBridge {
 public:
  VtkMouseBridge(vtkRenderWindow* window, std::function<void()> requestFrame);
  ~VtkMouseBridge();
  VtkMouseBridge(const VtkMouseBridge&) = delete;
  VtkMouseBridge& operator=(const VtkMouseBridge&) = delete;

  // Size of the render window in pixels, for VTK's flipped y.
  void setSize(int width, int height);
  void apply(const PointerInput& input);

 private:
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
};

}  // namespace ballcloth::widgets
