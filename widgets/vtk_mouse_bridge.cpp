#include "widgets/vtk_mouse_bridge.h"

#include <QMouseEvent>
#include <QWheelEvent>
#include <vtkCallbackCommand.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkRenderWindow.h>

namespace ballcloth::widgets {

VtkMouseBridge::VtkMouseBridge(vtkRenderWindow* window, std::function<void()> requestFrame)
    : interactor_(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New()) {
  interactor_->SetRenderWindow(window);
  interactor_->SetInteractorStyle(vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New());
  // The style asks for renders while dragging; turn them into repaints of the hosting widget.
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

void VtkMouseBridge::setPosition(const QPointF& pos, int modifiers, double pixelsPerPoint) {
  const QPointF p = pos * pixelsPerPoint;
  interactor_->SetEventInformationFlipY(static_cast<int>(p.x()), static_cast<int>(p.y()),
                                        (modifiers & Qt::ControlModifier) ? 1 : 0,
                                        (modifiers & Qt::ShiftModifier) ? 1 : 0);
}

void VtkMouseBridge::button(QMouseEvent* event, double pixelsPerPoint, bool pressed) {
  unsigned long vtkEvent = 0;
  switch (event->button()) {
    case Qt::LeftButton:
      vtkEvent = pressed ? vtkCommand::LeftButtonPressEvent : vtkCommand::LeftButtonReleaseEvent;
      break;
    case Qt::MiddleButton:
      vtkEvent = pressed ? vtkCommand::MiddleButtonPressEvent : vtkCommand::MiddleButtonReleaseEvent;
      break;
    case Qt::RightButton:
      vtkEvent = pressed ? vtkCommand::RightButtonPressEvent : vtkCommand::RightButtonReleaseEvent;
      break;
    default:
      return;
  }
  setPosition(event->position(), event->modifiers(), pixelsPerPoint);
  interactor_->InvokeEvent(vtkEvent, event);
}

void VtkMouseBridge::press(QMouseEvent* event, double pixelsPerPoint) {
  button(event, pixelsPerPoint, true);
}

void VtkMouseBridge::release(QMouseEvent* event, double pixelsPerPoint) {
  button(event, pixelsPerPoint, false);
}

void VtkMouseBridge::move(QMouseEvent* event, double pixelsPerPoint) {
  setPosition(event->position(), event->modifiers(), pixelsPerPoint);
  interactor_->InvokeEvent(vtkCommand::MouseMoveEvent, event);
}

void VtkMouseBridge::wheel(QWheelEvent* event, double pixelsPerPoint) {
  setPosition(event->position(), event->modifiers(), pixelsPerPoint);
  const int dy = event->angleDelta().y();
  if (dy > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
  if (dy < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
  event->accept();
}

}  // namespace ballcloth::widgets
