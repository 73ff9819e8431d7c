// The view router on the simulated hand with real panels and views: rows reach both plots, the
// 3-D view follows the sliders only in manual mode, and a new hand resets the views through the
// one reset path before anything else hears of it.
#include "app/gui/view_router.h"

#include <gtest/gtest.h>

#include <QTemporaryDir>
#include <QTest>

#include "app/gui/app_settings.h"
#include "app/gui/control_dock.h"
#include "app/gui/hand_controller.h"
#include "app/gui/run_launcher.h"
#include "widgets/panels/manual_panel.h"
#include "widgets/plots/orbit_plot.h"
#include "widgets/plots/time_plots.h"
#include "widgets/view3d/cloth_view.h"

namespace ballcloth::gui {
namespace {

constexpr int kTimeoutMs = 20000;

class ViewRouterTest : public ::testing::Test {
 protected:
  ViewRouterTest()
      : settings_(dir_.filePath(QStringLiteral("settings.ini"))),
        launcher_(controller_, settings_, {dock_.spin(), dock_.orbit(), dock_.parameters()},
                  dir_.filePath(QStringLiteral("sessions"))),
        router_(controller_, dock_, launcher_, {&view_, &orbitPlot_, &timePlots_},
                model::Params{}) {}
  ~ViewRouterTest() override { controller_.disconnectHand(); }

  void connectSimulated() {
    device::HandOptions o;
    o.kind = device::HandKind::kSimulated;
    controller_.connectHand(o);
    ASSERT_TRUE(QTest::qWaitFor([&] { return controller_.isConnected(); }, kTimeoutMs));
  }

  QTemporaryDir dir_;
  AppSettings settings_;
  HandController controller_;
  ControlDock dock_;
  widgets::ClothView view_;
  widgets::OrbitPlot orbitPlot_;
  widgets::TimePlots timePlots_;
  RunLauncher launcher_;
  ViewRouter router_;
};

TEST_F(ViewRouterTest, ANewHandResetsThePlotsBeforeAnyoneElseHearsOfIt) {
  connectSimulated();
  ASSERT_TRUE(QTest::qWaitFor([&] { return orbitPlot_.visibleCount() > 5; }, kTimeoutMs))
      << "no rows reached the plots";
  EXPECT_GT(router_.shownTimeS(), 0.0);

  std::size_t shownAtConnect = 1;
  QObject::connect(&controller_, &HandController::connected,
                   [&] { shownAtConnect = orbitPlot_.visibleCount(); });
  connectSimulated();
  EXPECT_EQ(shownAtConnect, 0u);
  EXPECT_EQ(router_.shownTimeS(), 0.0);
}

// Manual mode with a live hand and no run: the view shows the sliders' model, whatever rows come;
// in spin mode it shows the hand's rows.
TEST_F(ViewRouterTest, TheViewFollowsTheSlidersOnlyInManualMode) {
  dock_.setMode(RunMode::kManual);
  connectSimulated();
  ASSERT_TRUE(router_.followsSlider());
  dock_.manual()->setInput({12.0, -4.0});
  const model::Equilibrium slider = dock_.manual()->equilibrium();
  ASSERT_TRUE(slider.ok());
  const std::size_t before = orbitPlot_.visibleCount();
  ASSERT_TRUE(QTest::qWaitFor([&] { return orbitPlot_.visibleCount() > before + 5; }, kTimeoutMs));
  EXPECT_EQ(view_.equilibrium().u, slider.u) << "rows moved the view away from the sliders";

  dock_.setMode(RunMode::kSpin);
  EXPECT_FALSE(router_.followsSlider());
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return (view_.equilibrium().u - slider.u).norm() > 1.0; }, kTimeoutMs))
      << "the view did not take the hand's rows";
}

}  // namespace
}  // namespace ballcloth::gui
