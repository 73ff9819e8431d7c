// Drives the hand's Playback from the replay timeline and the timeline from the Playback: play and
// pause, step one sample either way, seek and speed; the timeline shows the hand's position.
// It does nothing while the controller's hand has no playback (a live hand).
#pragma once

#include <QObject>
#include <functional>

namespace ballcloth::widgets {
class ReplayTimeline;
}

namespace ballcloth::gui {

class HandController;

class TimelineBinding : public QObject {
  Q_OBJECT

 public:
  // shownTimeS: the time of the sample the views show now (a step back goes to the one before).
  // timeline and controller must outlive this object.
  TimelineBinding(widgets::ReplayTimeline& timeline, HandController& controller,
                  std::function<double()> shownTimeS, QObject* parent = nullptr);

 private:
  widgets::ReplayTimeline& timeline_;
  HandController& controller_;
  std::function<double()> shownTimeS_;
};

}  // namespace ballcloth::gui
