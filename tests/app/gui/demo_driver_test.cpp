// The --quit-after / --screenshot driver on the real window: it saves the whole window as a PNG of
// the window's size, closes the window and reports finished; an unwritable path is reported by
// name and the program still finishes.
#include "app/gui/demo_driver.h"

#include <gtest/gtest.h>

#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <memory>

#include "app/gui/app_settings.h"
#include "app/gui/main_window.h"

namespace ballcloth::gui {
namespace {

struct Window {
  QTemporaryDir dir;
  std::unique_ptr<AppSettings> settings;
  std::unique_ptr<MainWindow> window;

  explicit Window(const GuiOptions& options) {
    settings = std::make_unique<AppSettings>(dir.filePath(QStringLiteral("settings.ini")));
    window = std::make_unique<MainWindow>(options, *settings);
    window->resize(900, 600);
    window->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  }
};

GuiOptions demoOptions(const QString& screenshot, const QTemporaryDir& dir) {
  GuiOptions o;
  o.simulated = true;
  o.quitAfterS = 0.3;
  o.screenshotPath = screenshot.toStdString();
  o.recordDir = dir.filePath(QStringLiteral("sessions")).toStdString();
  return o;
}

TEST(DemoDriver, SavesTheWholeWindowThenClosesIt) {
  QTemporaryDir out;
  const QString path = out.filePath(QStringLiteral("shot.png"));
  const GuiOptions options = demoOptions(path, out);
  Window w(options);
  DemoDriver driver(options, *w.window);
  QSignalSpy finished(&driver, &DemoDriver::finished);
  driver.start();
  EXPECT_EQ(finished.count(), 0);  // not before quitAfterS
  ASSERT_TRUE(finished.wait(10000));
  EXPECT_EQ(driver.screenshotError(), QString());
  const QImage shot(path);
  ASSERT_FALSE(shot.isNull()) << "no PNG at " << path.toStdString();
  EXPECT_EQ(shot.size(), w.window->size() * w.window->devicePixelRatio());
  EXPECT_FALSE(w.window->isVisible());
}

TEST(DemoDriver, AnUnwritableScreenshotIsReportedByNameAndTheRunStillEnds) {
  QTemporaryDir out;
  const QString path = out.filePath(QStringLiteral("no/such/folder/shot.png"));
  const GuiOptions options = demoOptions(path, out);
  Window w(options);
  DemoDriver driver(options, *w.window);
  QSignalSpy finished(&driver, &DemoDriver::finished);
  driver.start();
  ASSERT_TRUE(finished.wait(10000));
  EXPECT_TRUE(driver.screenshotError().contains(path)) << driver.screenshotError().toStdString();
}

}  // namespace
}  // namespace ballcloth::gui
