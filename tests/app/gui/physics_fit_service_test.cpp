// The physics fit service with the box it reports to. The fits are the real
// device::fitPhysicsLinearMap on a 3 x 3 grid; to catch one running, the test holds it after its
// first settled input (a wrapper around the real fit's progress callback), so "while the fit runs"
// is a state the test forces, not a race it hopes to win.
#include "app/gui/physics_fit_service.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "widgets/panels/physics_fit_box.h"

namespace ballcloth::gui {
namespace {

constexpr int kFitTimeoutMs = 120000;

PhysicsFitService::Request coarseRequest() {
  PhysicsFitService::Request r;
  r.grid = {8.0, 8.0};  // 3 x 3 inputs
  return r;
}

// The real physics fit, held after its first settled input until the service's callback says
// stop (a cancel) or the test releases it.
class HeldFit {
 public:
  PhysicsFitService::FitFunction function() {
    return [this](const PhysicsFitService::Request& r, const model::FitProgressCallback& progress) {
      device::PhysicsFitOptions options;
      options.grid = r.grid;
      return device::fitPhysicsLinearMap(
          r.params, r.settings, options, [&](const model::FitProgress& at) {
            const bool go = progress(at);
            if (at.solved != 1 || at.stage != model::FitStage::kSolvingGrid) return go;
            held_ = true;
            while (!released_) {
              if (!progress(at)) return false;
              std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
            return go;
          });
    };
  }
  bool held() const { return held_; }
  void release() { released_ = true; }

 private:
  std::atomic<bool> held_{false};
  std::atomic<bool> released_{false};
};

TEST(PhysicsFitService, FitsInTheBackgroundAsTheDeviceDoes) {
  PhysicsFitService service;
  QSignalSpy finished(&service, &PhysicsFitService::finished);
  const PhysicsFitService::Request r = coarseRequest();
  service.request(r);
  EXPECT_TRUE(service.fitting());
  ASSERT_TRUE(finished.wait(kFitTimeoutMs));
  EXPECT_FALSE(service.fitting());
  const auto fit = finished.at(0).at(0).value<model::LinearFit>();
  ASSERT_TRUE(fit.ok) << fit.error;
  EXPECT_EQ(fit.inputs, 9);
  device::PhysicsFitOptions options;
  options.grid = r.grid;
  const device::PhysicsFit reference = device::fitPhysicsLinearMap(r.params, r.settings, options);
  EXPECT_EQ(fit.map.k, reference.fit.map.k) << "the same fit, on another thread";
  EXPECT_EQ(fit.map.B, reference.fit.map.B);
}

// The box offers the fit only while a physics bench is connected; while the fit runs it shows the
// inputs settled and Cancel; Cancel stops the real fit after the input it was on, and the box
// says it was cancelled and keeps no map.
TEST(PhysicsFitService, TheBoxShowsProgressAndCancelStopsTheFit) {
  HeldFit held;
  PhysicsFitService service(held.function());
  widgets::PhysicsFitBox box;
  QSignalSpy finished(&service, &PhysicsFitService::finished);
  model::Grid asked;
  connectPhysicsFitService(service, box, [&](const model::Grid& g) {
    asked = g;
    PhysicsFitService::Request r = coarseRequest();
    return r;
  });
  box.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&box));
  auto* fit = box.findChild<QPushButton*>(QStringLiteral("physicsFitButton"));
  auto* cancel = box.findChild<QPushButton*>(QStringLiteral("physicsFitCancel"));
  auto* bar = box.findChild<QProgressBar*>(QStringLiteral("physicsFitProgress"));
  auto* status = box.findChild<QLabel*>(QStringLiteral("physicsFitStatus"));
  auto* note = box.findChild<QLabel*>(QStringLiteral("physicsFitNote"));
  ASSERT_TRUE(fit && cancel && bar && status && note);
  EXPECT_TRUE(note->text().contains(QStringLiteral("a model, not data")))
      << note->text().toStdString();
  EXPECT_FALSE(fit->isEnabled()) << "no physics bench connected";
  EXPECT_TRUE(status->text().contains(QStringLiteral("physics bench")))
      << status->text().toStdString();
  QTest::mouseClick(fit, Qt::LeftButton);
  EXPECT_FALSE(service.fitting());

  box.setAvailable(true);
  ASSERT_TRUE(fit->isEnabled());
  EXPECT_EQ(box.grid().step, 10.0) << "the coarse grid is the first offered";
  QTest::mouseClick(fit, Qt::LeftButton);
  EXPECT_EQ(asked.step, 10.0);
  EXPECT_TRUE(service.fitting());
  EXPECT_TRUE(box.fitting());
  EXPECT_FALSE(fit->isEnabled());
  EXPECT_TRUE(cancel->isVisible());
  ASSERT_TRUE(QTest::qWaitFor([&] { return held.held(); }, kFitTimeoutMs));
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return bar->maximum() == 9 && bar->value() == 1; }, kFitTimeoutMs))
      << "the held fit's progress never reached the bar";

  QTest::mouseClick(cancel, Qt::LeftButton);
  EXPECT_FALSE(cancel->isEnabled()) << "one cancel is enough";
  ASSERT_TRUE(QTest::qWaitFor([&] { return !box.fitting(); }, kFitTimeoutMs));
  ASSERT_EQ(finished.count(), 1);
  const auto cancelled = finished.at(0).at(0).value<model::LinearFit>();
  EXPECT_EQ(cancelled.status, model::FitStatus::kCancelled);
  EXPECT_EQ(cancelled.error, "cancelled after 1 of 9 grid inputs");
  EXPECT_FALSE(box.fit());
  EXPECT_FALSE(cancel->isVisible());
  EXPECT_FALSE(bar->isVisible());
  EXPECT_TRUE(fit->isEnabled());
  EXPECT_TRUE(status->text().contains(QStringLiteral("cancelled"))) << status->text().toStdString();
}

// A fit that runs to its end puts its k and B in the box.
TEST(PhysicsFitService, TheBoxShowsTheFinishedFit) {
  HeldFit held;
  held.release();
  PhysicsFitService service(held.function());
  widgets::PhysicsFitBox box;
  connectPhysicsFitService(service, box, [](const model::Grid&) { return coarseRequest(); });
  box.setAvailable(true);
  box.requestFit();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !box.fitting(); }, kFitTimeoutMs));
  ASSERT_TRUE(box.fit());
  const QString result = box.findChild<QLabel*>(QStringLiteral("physicsFitResult"))->text();
  EXPECT_TRUE(result.startsWith(QStringLiteral("k = %1").arg(box.fit()->map.k, 0, 'f', 4)))
      << result.toStdString();
  EXPECT_TRUE(result.contains(QStringLiteral("9 of 9 inputs"))) << result.toStdString();
}

// Destroying the service mid-fit cancels the fit and waits for it; nothing is reported after.
TEST(PhysicsFitService, DestroyingTheServiceCancelsItsFit) {
  HeldFit held;
  auto service = std::make_unique<PhysicsFitService>(held.function());
  int reports = 0;
  QObject::connect(service.get(), &PhysicsFitService::finished, [&] { ++reports; });
  service->request(coarseRequest());
  ASSERT_TRUE(QTest::qWaitFor([&] { return held.held(); }, kFitTimeoutMs));
  service.reset();
  QCoreApplication::processEvents();
  EXPECT_EQ(reports, 0);
}

}  // namespace
}  // namespace ballcloth::gui
