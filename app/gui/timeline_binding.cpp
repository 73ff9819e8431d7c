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
    if (auto* r = controller_.replay()) {
      play ? r->play() : r->pause();
    }
  });
  connect(&timeline_, &ReplayTimeline::stepRequested, this, [this](int direction) {
    if (direction < 0) {
      stepBack();
    } else if (auto* r = controller_.replay()) {
      r->step();
    }
  });
  connect(&timeline_, &ReplayTimeline::seekRequested, this, [this](double tS) {
    if (auto* r = controller_.replay()) {
      const bool wasPlaying = r->playing();
      r->seek(tS);
      if (!wasPlaying) {
        r->step();  // paused: show the sample at the new time at once
      }
    }
  });
  connect(&timeline_, &ReplayTimeline::speedChanged, this, [this](double speed) {
    if (auto* r = controller_.replay()) {
      r->setSpeed(speed);
    }
  });
  connect(&controller_, &HandController::statusChanged, this, [this] {
    if (auto* r = controller_.replay()) {
      timeline_.setTimeS(r->positionS());
      timeline_.setPlaying(r->playing());
    }
  });
}

void TimelineBinding::stepBack() {
  auto* r = controller_.replay();
  if (r == nullptr) {
    return;
  }
  // One sample back: seek to the row before the one shown and emit it.
  const auto& rows = r->session().samples.rows;
  if (rows.empty()) {
    return;
  }
  const std::size_t i = r->rowIndexAt(shownTimeS_());
  r->seek(rows[i > 0 ? i - 1 : 0].sample.tS);
  r->step();
}

}  // namespace ballcloth::gui
