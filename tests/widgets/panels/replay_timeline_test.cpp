#include "widgets/panels/replay_timeline.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QSignalSpy>
#include <QSlider>

namespace ballcloth::widgets {
namespace {

TEST(ReplayTimeline, SeekingEmitsTheTimeAndShowingATimeDoesNot) {
  ReplayTimeline timeline;
  timeline.setDurationS(12.5);
  QSignalSpy seeks(&timeline, &ReplayTimeline::seekRequested);
  timeline.setTimeS(3.0);
  EXPECT_EQ(seeks.count(), 0);
  EXPECT_EQ(timeline.seekSlider()->value(), 3000);
  timeline.seekSlider()->setValue(7250);
  ASSERT_EQ(seeks.count(), 1);
  EXPECT_DOUBLE_EQ(seeks.takeFirst().at(0).toDouble(), 7.25);
  timeline.setTimeS(99.0);
  EXPECT_DOUBLE_EQ(timeline.timeS(), 12.5);  // clamped to the recording
}

TEST(ReplayTimeline, OffersSpeedsFromATenthToTenTimes) {
  ReplayTimeline timeline;
  const auto& speeds = ReplayTimeline::speeds();
  EXPECT_DOUBLE_EQ(speeds.front(), 0.1);
  EXPECT_DOUBLE_EQ(speeds.back(), 10.0);
  EXPECT_DOUBLE_EQ(timeline.speed(), 1.0);
  QSignalSpy spy(&timeline, &ReplayTimeline::speedChanged);
  auto* combo = timeline.findChild<QComboBox*>(QStringLiteral("replaySpeed"));
  ASSERT_NE(combo, nullptr);
  combo->setCurrentIndex(combo->count() - 1);
  ASSERT_EQ(spy.count(), 1);
  EXPECT_DOUBLE_EQ(spy.takeFirst().at(0).toDouble(), 10.0);
}

}  // namespace
}  // namespace ballcloth::widgets
