#include "widgets/view3d/vtk_mouse_bridge.h"

#include <QMouseEvent>
#include <QWheelEvent>
#include <vtkCallbackCommand.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderWindow.h>

namespace ballcloth::widgets {

namespace {

PointerInput::Button buttonOf(Qt::MouseButton b) {
  switch (b) {
    case Qt::LeftButton:
      return PointerInput::Button::kLeft;
    case Qt::MiddleButton:
      return PointerInput::Button::kMiddle;
    case Qt::RightButton:
      return PointerInput::Button::kRight;
    default:
      return PointerInput::Button::kNone;
  }
}

unsigned long vtkButtonEvent(PointerInput::Button b, bool pressed) {
  switch (b) {
    case PointerInput::Button::kLeft:
      return pressed ? vtkCommand::LeftButtonPressEvent : vtkCommand::LeftButtonReleaseEvent;
    case PointerInput::Button::kMiddle:
      return pressed ? vtkCommand::MiddleButtonPressEvent : vtkCommand::MiddleButtonReleaseEvent;
    case PointerInput::Button::kRight:
      return pressed ? vtkCommand::RightButtonPressEvent : vtkCommand::RightButtonReleaseEvent;
    case PointerInput::Button::kNone:
      break;
  }
  return vtkCommand::NoEvent;
}

}  // namespace

PointerInput pointerInput(const QMouseEvent& event, PointerInput::Kind kind,
                          double pixelsPerPoint) {
  PointerInput in;
  in.kind = kind;
  in.button = buttonOf(event.button());
  in.renderPos = event.position() * pixelsPerPoint;
  in.control = event.modifiers() & Qt::ControlModifier;
  in.shift = event.modifiers() & Qt::ShiftModifier;
  return in;
}

PointerInput pointerInput(const QWheelEvent& event, double pixelsPerPoint) {
  PointerInput in;
  in.kind = PointerInput::Kind::kWheel;
  in.renderPos = event.position() * pixelsPerPoint;
  in.control = event.modifiers() & Qt::ControlModifier;
  in.shift = event.modifiers() & Qt::ShiftModifier;
  const int dy = event.angleDelta().y();
  in.wheelSteps = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  return in;
}

VtkMouseBridge::VtkMouseBridge(vtkRenderWindow* window, std::function<void()> requestFrame)
    : interactor_(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New()) {
  interactor_->SetRenderWindow(window);
  interactor_->SetInteractorStyle(vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New());
  // The style asks for renders while dragging; turn them into frame requests of the host.
  interactor_->EnableRenderOff();
  auto* fn = new std::function<void()>(std::move(requestFrame));
  auto cmd = vtkSmartPointer<vtkCallbackCommand>::New();
  cmd->SetClientData(fn);
  cmd->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    (*static_cast<std::function<void()>*>(client))();
  });
  cmd->SetClientDataDeleteCallback(
      [](void* client) { delete static_cast<std::function<void()>*>(client); });
  interactor_->AddObserver(vtkCommand::RenderEvent, cmd);
  interactor_->Initialize();
}

VtkMouseBridge::~VtkMouseBridge() = default;

void VtkMouseBridge::setSize(int width, int height) { interactor_->UpdateSize(width, height); }

void VtkMouseBridge::apply(const PointerInput& in) {
  interactor_->SetEventInformationFlipY(static_cast<int>(in.renderPos.x()),
                                        static_cast<int>(in.renderPos.y()), in.control ? 1 : 0,
                                        in.shift ? 1 : 0);
  switch (in.kind) {
    case PointerInput::Kind::kPress:
    case PointerInput::Kind::kRelease: {
      const unsigned long e = vtkButtonEvent(in.button, in.kind == PointerInput::Kind::kPress);
      if (e != vtkCommand::NoEvent) interactor_->InvokeEvent(e);
      break;
    }
    case PointerInput::Kind::kMove:
      interactor_->InvokeEvent(vtkCommand::MouseMoveEvent);
      break;
    case PointerInput::Kind::kWheel:
      if (in.wheelSteps > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
      if (in.wheelSteps < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
      break;
  }
}

}  // namespace ballcloth::widgets
