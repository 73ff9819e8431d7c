// The real program without a display, as the README offers it: `ballcloth -platform offscreen
// --simulated --quit-after 3` (and the same through QT_QPA_PLATFORM) with DISPLAY and
// WAYLAND_DISPLAY unset. The 3-D view gets no OpenGL there; the window must open without it, say
// why in the view's place, run the simulated hand and write its screenshot, and exit with 0.
#include <gtest/gtest.h>

#include <QColor>
#include <QImage>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRect>
#include <QTemporaryDir>

namespace ballcloth::gui {
namespace {

constexpr int kRunTimeoutMs = 60000;

struct Run {
  int exitCode = -1;
  QProcess::ExitStatus exitStatus = QProcess::CrashExit;
  QString output;
  QImage screenshot;
};

// Runs ballcloth with args and no display; Qt's platform from env (QT_QPA_PLATFORM) when set.
Run runWithoutDisplay(const QStringList& args, const QString& qpaPlatform = {}) {
  QTemporaryDir home;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.remove(QStringLiteral("DISPLAY"));
  env.remove(QStringLiteral("WAYLAND_DISPLAY"));
  env.remove(QStringLiteral("QT_QPA_PLATFORM"));
  if (!qpaPlatform.isEmpty()) env.insert(QStringLiteral("QT_QPA_PLATFORM"), qpaPlatform);
  // Settings, sessions and Qt's runtime folder of its own: the user's are never touched.
  env.insert(QStringLiteral("XDG_CONFIG_HOME"), home.filePath(QStringLiteral("config")));
  env.insert(QStringLiteral("XDG_DATA_HOME"), home.filePath(QStringLiteral("data")));
  env.insert(QStringLiteral("XDG_RUNTIME_DIR"), home.path());
  const QString shot = home.filePath(QStringLiteral("shot.png"));
  QProcess p;
  p.setProcessEnvironment(env);
  p.setProcessChannelMode(QProcess::MergedChannels);
  p.start(QStringLiteral(BALLCLOTH_GUI_PATH),
          args + QStringList{QStringLiteral("--simulated"), QStringLiteral("--quit-after"),
                             QStringLiteral("3"), QStringLiteral("--screenshot"), shot});
  Run r;
  if (!p.waitForFinished(kRunTimeoutMs)) {
    p.kill();
    p.waitForFinished();
  }
  r.exitCode = p.exitCode();
  r.exitStatus = p.exitStatus();
  r.output = QString::fromLocal8Bit(p.readAll());
  r.screenshot.load(shot);
  return r;
}

// The bounding box of the pixels of colour c, and how many there are.
QRect regionOf(const QImage& image, QColor c, long* count) {
  QRect box;
  *count = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (image.pixelColor(x, y) == c) {
        box |= QRect(x, y, 1, 1);
        ++*count;
      }
    }
  }
  return box;
}

void expectAWindowWithTheViewsMessage(const Run& r) {
  EXPECT_EQ(r.exitStatus, QProcess::NormalExit) << r.output.toStdString();
  EXPECT_EQ(r.exitCode, 0) << r.output.toStdString();
  EXPECT_FALSE(r.output.contains(QStringLiteral("bad X server connection")))
      << r.output.toStdString();
  ASSERT_FALSE(r.screenshot.isNull()) << r.output.toStdString();
  const QImage image = r.screenshot.convertToFormat(QImage::Format_RGB32);
  ASSERT_GT(image.width(), 600);
  ASSERT_GT(image.height(), 400);
  // The 3-D view's place: its dark background, a large block of the window...
  long dark = 0;
  const QRect view = regionOf(image, QColor(0x14, 0x16, 0x1a), &dark);
  EXPECT_GT(dark, image.width() * image.height() / 20) << "no 3-D view's place in the window";
  // ...with the message in light text inside it.
  long light = 0;
  for (int y = view.top(); y <= view.bottom(); ++y) {
    for (int x = view.left(); x <= view.right(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (c.red() > 0xa0 && c.green() > 0xa0 && c.blue() > 0xa0) ++light;
    }
  }
  EXPECT_GT(light, 200) << "no message where the 3-D view would be";
  // Everything else is there: the emergency stop's red button among it.
  long red = 0;
  regionOf(image, QColor(0xc6, 0x28, 0x28), &red);
  EXPECT_GT(red, 2000) << "no emergency stop button";
}

TEST(Main, RunsOnTheOffscreenPlatformWithoutADisplay) {
  expectAWindowWithTheViewsMessage(
      runWithoutDisplay({QStringLiteral("-platform"), QStringLiteral("offscreen")}));
}

TEST(Main, RunsWithQtQpaPlatformOffscreenWithoutADisplay) {
  expectAWindowWithTheViewsMessage(runWithoutDisplay({}, QStringLiteral("offscreen")));
}

}  // namespace
}  // namespace ballcloth::gui
