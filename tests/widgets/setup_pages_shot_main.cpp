// Screenshots of the bench set-up pages, each hosted in a plain QWizard at 1280x800 against
// ballcloth-sim's bench served in-process (tests/support/bench_thread.h, a calibrated simulation
// with a gyro bias of (0.5, -0.3, 0.2) deg/s and a mounting tilt of roll 3, pitch -2 deg, not
// data). Each page is driven through a few steps first, so the picture shows results.
// Not a unit test: run under Xvfb, e.g.
//   xvfb-run -a -s "-screen 0 1280x800x24" ballcloth-setup-pages-shot OUT_DIR [ja]
// writes OUT_DIR/fingertip_zero_page.png, imu_setup_page.png, save_profile_page.png.
#include <QApplication>
#include <QDir>
#include <QPushButton>
#include <QTest>
#include <QTranslator>
#include <QWizard>
#include <cstdio>

#include "tests/support/bench_thread.h"
#include "widgets/setup/fingertip_zero_page.h"
#include "widgets/setup/imu_setup_page.h"
#include "widgets/setup/save_profile_page.h"

using namespace ballcloth;

namespace {

template <class Page>
bool waitIdle(Page& page) {
  return QTest::qWaitFor([&] { return !page.busy(); }, 20000);
}

bool shoot(QWizard& wizard, const QString& path) {
  wizard.resize(1280, 800);
  wizard.show();
  if (!QTest::qWaitForWindowExposed(&wizard)) return false;
  QTest::qWait(200);
  const bool ok = wizard.grab().save(path);
  std::printf("%s %s\n", ok ? "wrote" : "could not write", qPrintable(path));
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: ballcloth-setup-pages-shot OUT_DIR [ja]\n");
    return 2;
  }
  const QString out = QString::fromLocal8Bit(argv[1]);
  QDir().mkpath(out);
  QTranslator translator;
  if (argc > 2 && QString::fromLocal8Bit(argv[2]) == QStringLiteral("ja")) {
    if (translator.load(QStringLiteral(BALLCLOTH_QM_DIR "/ballcloth_ja.qm"))) {
      app.installTranslator(&translator);
    } else {
      std::fprintf(stderr, "no %s/ballcloth_ja.qm (build ballcloth_gui first): English\n",
                   BALLCLOTH_QM_DIR);
    }
  }
  const QString suffix =
      argc > 2 ? QStringLiteral("_") + QString::fromLocal8Bit(argv[2]) : QString();

  device::BenchOptions options;
  options.imu.gyroBiasDps = {0.5, -0.3, 0.2};
  options.imu.gyroNoiseDps = 0.05;
  options.imuMountingTiltDeg = {3.0, -2.0};
  testing::BenchThread bench("setup-shot", options);
  if (!bench.ok()) {
    std::fprintf(stderr, "bench: %s\n", bench.error().c_str());
    return 1;
  }
  widgets::BenchSetupContext context;
  context.servoPort = bench.servoLink();
  context.imuPort = bench.imuLink();
  bool ok = true;
  {
    QWizard wizard;
    auto* page = new widgets::FingertipZeroPage(context);
    wizard.addPage(page);
    page->jogButton(0, 1.0)->click();
    ok = waitIdle(*page) && ok;
    page->jogButton(1, -0.1)->click();
    ok = waitIdle(*page) && ok;
    page->zeroButton()->click();
    ok = waitIdle(*page) && ok;
    page->checkButton()->click();
    ok = waitIdle(*page) && ok;
    ok = shoot(wizard,
               out + QStringLiteral("/fingertip_zero_page") + suffix + QStringLiteral(".png")) &&
         ok;
  }
  {
    QWizard wizard;
    auto* page = new widgets::ImuSetupPage(context);
    wizard.addPage(page);
    page->detectButton()->click();
    ok = waitIdle(*page) && ok;
    page->biasButton()->click();
    ok = waitIdle(*page) && ok;
    page->levelButton()->click();
    ok = waitIdle(*page) && ok;
    ok = shoot(wizard, out + QStringLiteral("/imu_setup_page") + suffix + QStringLiteral(".png")) &&
         ok;
  }
  {
    QWizard wizard;
    auto* page = new widgets::SaveProfilePage(context, out + QStringLiteral("/bench_profile.json"));
    wizard.addPage(page);
    page->saveButton()->click();
    ok = waitIdle(*page) && ok;
    ok = shoot(wizard,
               out + QStringLiteral("/save_profile_page") + suffix + QStringLiteral(".png")) &&
         ok;
  }
  return ok ? 0 : 1;
}
