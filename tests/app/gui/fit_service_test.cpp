// The fit service alone and with the parameters panel it reports to. Fits that must be caught
// running are held on gates the test opens, so "while the fit runs" is a state the test forces,
// not a race it hopes to win; the fits that matter are the real model::fitLinearMap.
#include "app/gui/fit_service.h"

#include <gtest/gtest.h>

#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <set>

#include "widgets/panels/parameters_panel.h"

namespace ballcloth::gui {
namespace {

constexpr int kFitTimeoutMs = 30000;

model::Params withA(double a) {
  model::Params p;
  p.a = a;
  return p;
}

// A fit function held at "3 of 10 inputs solved" until the test opens the gate for its geometry
// (by a) or the fit is cancelled; it then returns the real fit, or a cancelled one.
class GatedFit {
 public:
  FitService::FitFunction function() {
    return [this](const model::Params& p, const model::Grid& g,
                  const model::FitProgressCallback& progress) { return run(p, g, progress); };
  }
  void open(double a) {
    {
      std::lock_guard lock(mutex_);
      open_.insert(a);
    }
    cv_.notify_all();
  }
  // Blocks until n fits have reached the gate.
  void waitHeld(int n) {
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [&] { return held_ >= n; });
  }
  int cancelled() const { return cancelled_; }

 private:
  model::LinearFit run(const model::Params& p, const model::Grid& g,
                       const model::FitProgressCallback& progress) {
    std::unique_lock lock(mutex_);
    ++held_;
    cv_.notify_all();
    // The callback is how a fit hears a cancel; poll it every millisecond on the worker.
    while (!open_.contains(p.a)) {
      if (!progress({model::FitStage::kSolvingGrid, 3, 10})) {
        ++cancelled_;
        model::LinearFit fit;
        fit.status = model::FitStatus::kCancelled;
        fit.error = "cancelled";
        return fit;
      }
      cv_.wait_for(lock, std::chrono::milliseconds(1));
    }
    lock.unlock();
    return model::fitLinearMap(p, g, progress);
  }

  std::mutex mutex_;
  std::condition_variable cv_;
  std::set<double> open_;
  int held_ = 0;
  std::atomic<int> cancelled_{0};
};

TEST(FitService, FitsInTheBackgroundAndMatchesTheModel) {
  FitService service;
  QSignalSpy finished(&service, &FitService::finished);
  QSignalSpy fitted(&service, &FitService::fitted);
  service.request(model::Params{}, model::Grid{});
  EXPECT_TRUE(service.fitting());
  ASSERT_TRUE(finished.wait(kFitTimeoutMs));
  EXPECT_FALSE(service.fitting());
  const auto fit = finished.at(0).at(0).value<model::LinearFit>();
  ASSERT_TRUE(fit.ok) << fit.error;
  const model::LinearFit reference = model::fitLinearMap(model::Params{});
  EXPECT_EQ(fit.map.k, reference.map.k);
  EXPECT_EQ(fit.map.B, reference.map.B);
  ASSERT_EQ(fitted.count(), 1);
}

// The panel shows a fit while it runs (busy bar counting the inputs, Cancel, what it fits) and the
// result once it has returned.
TEST(FitService, ThePanelShowsTheFitRunningAndThenItsResult) {
  GatedFit gate;
  FitService service(gate.function());
  widgets::ParametersPanel panel;
  connectFitService(service, panel);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  auto* result = panel.findChild<QLabel*>(QStringLiteral("fitResult"));
  auto* status = panel.findChild<QLabel*>(QStringLiteral("fitStatus"));
  auto* bar = panel.findChild<QProgressBar*>(QStringLiteral("fitProgress"));
  auto* cancel = panel.findChild<QPushButton*>(QStringLiteral("cancelFit"));
  ASSERT_TRUE(result && status && bar && cancel);

  panel.setParams(withA(90.0));
  panel.fitNow();
  gate.waitHeld(1);
  EXPECT_TRUE(service.fitting());
  EXPECT_TRUE(panel.fitting());
  EXPECT_TRUE(cancel->isVisible());
  EXPECT_TRUE(cancel->isEnabled());
  EXPECT_TRUE(bar->isVisible());
  EXPECT_TRUE(status->text().startsWith(QStringLiteral("Fitting k and B for a = 90.0 mm")))
      << status->text().toStdString();
  ASSERT_TRUE(QTest::qWaitFor([&] { return bar->maximum() == 10; }, kFitTimeoutMs))
      << "the progress of the held fit never reached the bar";
  EXPECT_EQ(bar->value(), 3);
  EXPECT_EQ(result->text(), QStringLiteral("No fit yet."));
  EXPECT_FALSE(panel.fit());

  gate.open(90.0);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !panel.fitting(); }, kFitTimeoutMs));
  ASSERT_TRUE(panel.fit());
  const model::LinearFit expected = model::fitLinearMap(withA(90.0));
  EXPECT_EQ(panel.fit()->map.k, expected.map.k);
  EXPECT_TRUE(result->text().startsWith(QStringLiteral("k = %1").arg(expected.map.k, 0, 'f', 4)))
      << result->text().toStdString();
  EXPECT_FALSE(cancel->isVisible());
  EXPECT_FALSE(bar->isVisible());
  EXPECT_TRUE(panel.fitIsCurrent());
  EXPECT_EQ(gate.cancelled(), 0);
}

// Cancel stops the held fit; the previous k and B stay, shown and in use, and the cancel is no
// news for the rest of the program (no fitted()).
TEST(FitService, CancelKeepsThePreviousFit) {
  GatedFit gate;
  gate.open(75.0);
  FitService service(gate.function());
  widgets::ParametersPanel panel;
  connectFitService(service, panel);
  QSignalSpy fitted(&service, &FitService::fitted);
  panel.fitNow();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !panel.fitting() && panel.fit(); }, kFitTimeoutMs));
  ASSERT_EQ(fitted.count(), 1);
  const model::LinearFit old = *panel.fit();

  panel.setParams(withA(90.0));
  panel.fitNow();
  gate.waitHeld(2);
  panel.findChild<QPushButton*>(QStringLiteral("cancelFit"))->click();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !panel.fitting(); }, kFitTimeoutMs));
  EXPECT_EQ(gate.cancelled(), 1);
  EXPECT_EQ(fitted.count(), 1);
  EXPECT_EQ(panel.fit()->map.k, old.map.k);
  EXPECT_EQ(panel.fitParams().a, 75.0);
  EXPECT_FALSE(panel.fitIsCurrent());
  const QString status = panel.findChild<QLabel*>(QStringLiteral("fitStatus"))->text();
  EXPECT_TRUE(status.contains(QStringLiteral("cancelled"))) << status.toStdString();
}

// A request while a fit runs cancels it, drops its result and fits the newest request only.
TEST(FitService, ANewRequestSupersedesTheRunningFit) {
  GatedFit gate;
  gate.open(90.0);
  FitService service(gate.function());
  QSignalSpy started(&service, &FitService::started);
  QSignalSpy finished(&service, &FitService::finished);
  service.request(withA(80.0), model::Grid{});
  gate.waitHeld(1);
  service.request(withA(85.0), model::Grid{});  // forgotten: superseded before it starts
  service.request(withA(90.0), model::Grid{});
  ASSERT_TRUE(QTest::qWaitFor([&] { return !service.fitting(); }, kFitTimeoutMs));
  EXPECT_EQ(started.count(), 3);
  ASSERT_EQ(finished.count(), 1);
  EXPECT_EQ(finished.at(0).at(1).value<model::Params>().a, 90.0);
  EXPECT_TRUE(finished.at(0).at(0).value<model::LinearFit>().ok);
  EXPECT_EQ(gate.cancelled(), 1) << "the fit for a = 80 was asked to stop";
}

// Destroying the service mid-fit cancels the fit and waits for it; nothing is reported after.
TEST(FitService, DestroyingTheServiceCancelsItsFit) {
  GatedFit gate;
  auto service = std::make_unique<FitService>(gate.function());
  int reports = 0;
  QObject::connect(service.get(), &FitService::finished, [&] { ++reports; });
  service->request(withA(90.0), model::Grid{});
  gate.waitHeld(1);
  service.reset();
  EXPECT_EQ(gate.cancelled(), 1);
  QCoreApplication::processEvents();
  EXPECT_EQ(reports, 0);
}

}  // namespace
}  // namespace ballcloth::gui
