// The main window on a small screen (a 1024x640 projector): its frame fits, the emergency stop and
// Start/Stop are on screen without scrolling, every tab shows without scroll buttons, and the
// plots keep their legends off the data. In English and in Japanese (longer strings).
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QDir>
#include <QDockWidget>
#include <QPushButton>
#include <QTabBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QTranslator>
#include <memory>

#include "app/gui/app_settings.h"
#include "app/gui/control_dock.h"
#include "app/gui/main_window.h"
#include "app/gui/translation.h"
#include "widgets/view3d/cloth_view.h"
#include "widgets/plots/orbit_plot.h"
#include "widgets/panels/replay_timeline.h"
#include "widgets/panels/run_control.h"
#include "widgets/plots/time_plot.h"
#include "widgets/plots/time_plots.h"

namespace ballcloth::gui {
namespace {

const QSize kSmallScreen(1024, 640);
// Room a window manager's title bar and borders take on top of the window itself.
const QSize kFrameAllowance(8, 40);

// Visible on screen: some of it is painted, and all of it lies inside the window.
void expectShownInside(const QWidget* w, const QWidget* window) {
  ASSERT_NE(w, nullptr);
  EXPECT_TRUE(w->isVisible()) << w->objectName().toStdString();
  EXPECT_FALSE(w->visibleRegion().isEmpty()) << w->objectName().toStdString();
  const QRect inWindow(w->mapTo(window, QPoint(0, 0)), w->size());
  EXPECT_TRUE(window->rect().contains(inWindow))
      << w->objectName().toStdString() << " at " << inWindow.x() << "," << inWindow.y() << " "
      << inWindow.width() << "x" << inWindow.height();
}

class MainWindowLayout : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    if (QString::fromLatin1(GetParam()) != QStringLiteral("en")) {
      QString error;
      ASSERT_EQ(installTranslation(*qApp, QString::fromLatin1(GetParam()), &error),
                QString::fromLatin1(GetParam()))
          << error.toStdString();
    }
    settings_ = std::make_unique<AppSettings>(dir_.filePath(QStringLiteral("settings.ini")));
    GuiOptions options;
    options.simulated = true;
    options.recordDir = dir_.filePath(QStringLiteral("sessions")).toStdString();
    window_ = std::make_unique<MainWindow>(options, *settings_);
    window_->resize(kSmallScreen);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    QTest::qWait(50);  // the fit after the first show
  }
  void TearDown() override {
    window_.reset();
    for (QTranslator* t : qApp->findChildren<QTranslator*>()) {
      QCoreApplication::removeTranslator(t);
      delete t;
    }
  }

  QTemporaryDir dir_;
  std::unique_ptr<AppSettings> settings_;
  std::unique_ptr<MainWindow> window_;
};

TEST_P(MainWindowLayout, FitsA1024x640ScreenWithTheStopsInSight) {
  MainWindow& w = *window_;
  const QSize minimum = w.minimumSizeHint();
  EXPECT_LE(minimum.width() + kFrameAllowance.width(), kSmallScreen.width());
  EXPECT_LE(minimum.height() + kFrameAllowance.height(), kSmallScreen.height());
  EXPECT_LE(w.frameGeometry().width(), kSmallScreen.width());
  EXPECT_LE(w.frameGeometry().height(), kSmallScreen.height());
  EXPECT_EQ(w.size(), kSmallScreen);  // nothing forced the window larger than asked

  // BALLCLOTH_LAYOUT_SHOTS=DIR saves each page as DIR/layout_<lang>_<page>.png to look at.
  const QString shots = qEnvironmentVariable("BALLCLOTH_LAYOUT_SHOTS");
  for (ControlDock::Page page :
       {ControlDock::Page::kManual, ControlDock::Page::kSpin, ControlDock::Page::kOrbit,
        ControlDock::Page::kSetup, ControlDock::Page::kExperiments}) {
    w.controlDock()->showPage(page);
    QCoreApplication::processEvents();
    SCOPED_TRACE(static_cast<int>(page));
    if (!shots.isEmpty()) {
      w.grab().save(QDir(shots).filePath(
          QStringLiteral("layout_%1_%2.png").arg(GetParam()).arg(static_cast<int>(page))));
    }
    expectShownInside(w.runControl()->emergencyStopButton(), &w);
    expectShownInside(w.runControl()->startButton(), &w);
    expectShownInside(w.runControl()->stopButton(), &w);
  }

  // The dock takes what its pages need, and leaves the 3-D view and the plots room to be useful.
  const QWidget* view = w.clothView();
  EXPECT_GE(view->width(), 300);
  EXPECT_GE(view->height(), 400);
  EXPECT_GE(w.timePlots()->width(), 240);

  const QTabBar* bar = w.controlDock()->tabs()->tabBar();
  ASSERT_EQ(bar->count(), 5);
  for (int i = 0; i < bar->count(); ++i) {
    EXPECT_TRUE(bar->rect().contains(bar->tabRect(i))) << "tab " << i << " is cut off";
    EXPECT_FALSE(bar->tabText(i).isEmpty());
  }
  for (const QToolButton* scroll : bar->findChildren<QToolButton*>()) {
    EXPECT_FALSE(scroll->isVisible()) << "the tab bar scrolls";
  }
}

// A replay adds the timeline dock at the bottom: the window must still fit.
TEST_P(MainWindowLayout, StillFitsWithTheReplayTimelineShown) {
  MainWindow& w = *window_;
  auto* timelineDock = qobject_cast<QDockWidget*>(w.timeline()->parentWidget());
  ASSERT_NE(timelineDock, nullptr);
  timelineDock->show();
  QCoreApplication::processEvents();
  EXPECT_LE(w.minimumSizeHint().height() + kFrameAllowance.height(), kSmallScreen.height());
  EXPECT_EQ(w.size(), kSmallScreen);
  expectShownInside(w.runControl()->emergencyStopButton(), &w);
  expectShownInside(w.timeline(), &w);
}

TEST_P(MainWindowLayout, PlotLegendsStayOffTheDataAtTheSmallSize) {
  MainWindow& w = *window_;
  const widgets::TimePlots* plots = w.timePlots();
  for (const widgets::TimePlot* p :
       {plots->xcPlot(), plots->ycPlot(), plots->spinPlot(), plots->eulerPlot()}) {
    const widgets::PlotLayout layout = p->plotLayout();
    EXPECT_FALSE(layout.legend.intersects(layout.plot));
    EXPECT_TRUE(QRectF(p->rect()).contains(layout.legend));
    EXPECT_GT(layout.plot.height(), 30.0);
  }
  const widgets::PlotLayout orbit = w.orbitPlot()->plotLayout();
  EXPECT_FALSE(orbit.legend.intersects(orbit.plot));
  EXPECT_TRUE(QRectF(w.orbitPlot()->rect()).contains(orbit.legend));
  EXPECT_GT(orbit.plot.width(), 60.0);
}

TEST_P(MainWindowLayout, SetupKeepsTheModeChosenBefore) {
  MainWindow& w = *window_;
  w.setMode(MainWindow::Mode::kOrbit);
  w.controlDock()->showPage(ControlDock::Page::kSetup);
  EXPECT_EQ(w.mode(), MainWindow::Mode::kOrbit);
  w.setMode(MainWindow::Mode::kSpin);
  EXPECT_EQ(w.mode(), MainWindow::Mode::kSpin);
  EXPECT_EQ(w.controlDock()->tabs()->currentIndex(), static_cast<int>(ControlDock::Page::kSpin));
}

INSTANTIATE_TEST_SUITE_P(Languages, MainWindowLayout, ::testing::Values("en", "ja"));

}  // namespace
}  // namespace ballcloth::gui
