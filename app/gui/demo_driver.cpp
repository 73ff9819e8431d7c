#include "app/gui/demo_driver.h"

#include <QTimer>
#include <cstdio>
#include <utility>

#include "app/gui/main_window.h"
#include "widgets/view3d/cloth_view.h"

namespace ballcloth::gui {

DemoDriver::DemoDriver(GuiOptions options, MainWindow& window, QObject* parent)
    : QObject(parent), options_(std::move(options)), window_(window) {}

void DemoDriver::start() {
  if (options_.bench) {
    meter_.attach(window_.clothView());
    meter_.start();
  }
  if (options_.quitAfterS) {
    QTimer::singleShot(static_cast<int>(*options_.quitAfterS * 1000.0), this, &DemoDriver::finish);
  }
}

void DemoDriver::finish() {
  if (!options_.screenshotPath.empty()) {
    const QString path = QString::fromStdString(options_.screenshotPath);
    // The whole window as it is on screen, just before it closes.
    if (!window_.grab().save(path)) {
      screenshotError_ = tr("could not write the screenshot %1").arg(path);
      std::fprintf(stderr, "ballcloth: %s\n", qPrintable(screenshotError_));
    }
  }
  if (options_.bench) {
    std::printf("%s\n", qPrintable(meter_.report()));
  }
  window_.close();
  emit finished();
}

}  // namespace ballcloth::gui
