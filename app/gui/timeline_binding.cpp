#include "app/gui/timeline_binding.h"

#include <utility>

#include "app/gui/hand_controller.h"
#include "widgets/panels/replay_timeline.h"

namespace ballcloth::gui {

TimelineBinding::TimelineBinding(widgets::ReplayTimeline& timeline, HandController& controller,
                                 std::function<double()> shownTimeS, QObject* parent)
    : QObject(parent),
      timeline_(timeline),
      controller_(controller),
      shownTimeS_(std::move(shownTimeS)) {
  using widgets::ReplayTimeline;
  connect(&timeline_, &ReplayTimeline::playRequested, this, [this](bool play) {
    if (auto* r = controller_.playback()) {
      play ? r->play() : r->pause();
    }
  });
  connect(&timeline_, &ReplayTimeline::stepRequested, this, [this](int direction) {
    auto* r = controller_.playback();
    if (r == nullptr) return;
    // One sample back is relative to the one the views show, not to the playback head.
    direction < 0 ? r->stepBack(shownTimeS_()) : r->step();
  });
  connect(&timeline_, &ReplayTimeline::seekRequested, this, [this](double tS) {
    if (auto* r = controller_.playback()) {
      const bool wasPlaying = r->playing();
      r->seek(tS);
      if (!wasPlaying) {
        r->step();  // paused: show the sample at the new time at once
      }
    }
  });
  connect(&timeline_, &ReplayTimeline::speedChanged, this, [this](double speed) {
    if (auto* r = controller_.playback()) {
      r->setSpeed(speed);
    }
  });
  connect(&controller_, &HandController::statusChanged, this, [this] {
    if (auto* r = controller_.playback()) {
      timeline_.setTimeS(r->positionS());
      timeline_.setPlaying(r->playing());
    }
  });
}

}  // namespace ballcloth::gui
