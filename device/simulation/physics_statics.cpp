#include "device/simulation/physics_statics.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "model/number_text.h"

namespace ballcloth::device {
namespace {

// CPU seconds of the calling thread (the machine may be loaded: wall time says little).
double threadCpuS() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The step of the fingertip ramps, s: the simulated hand's control period.
constexpr double kRampStepS = 0.001;

// Moves the fingertips in a straight line to z at speed, then settles; the settling time is what
// it returns, or nothing on a failure (ball.failure() says why).
std::optional<double> moveAndSettle(PhysicsBall& ball, const Eigen::Vector2d& z,
                                    const PhysicsStaticsOptions& o) {
  const Eigen::Vector2d from = ball.fingertipsMm();
  const double durationS = (z - from).cwiseAbs().maxCoeff() / o.rampSpeedMmPerS;
  const int steps = static_cast<int>(std::ceil(durationS / kRampStepS));
  for (int k = 1; k <= steps; ++k) {
    if (!ball.step(durationS / steps, from + (z - from) * (static_cast<double>(k) / steps))) {
      return std::nullopt;
    }
  }
  return ball.settle(o.criterion);
}

PhysicsStatics rest(const PhysicsBall& ball, const Eigen::Vector2d& z, double settleS) {
  PhysicsStatics out;
  out.ok = true;
  out.u = z;
  out.Xc = ball.contactMm();
  out.xG = ball.centreMm();
  out.stretchPct = ball.maxStretchPct();
  out.settleS = settleS;
  return out;
}

PhysicsStatics failed(const Eigen::Vector2d& z, PhysicsFailure f) {
  PhysicsStatics out;
  out.u = z;
  out.failure = std::move(f);
  return out;
}

}  // namespace

PhysicsStatics settlePhysics(const model::Params& p, const PhysicsSettings& s,
                             const Eigen::Vector2d& z, const PhysicsStaticsOptions& options) {
  const double cpu0 = threadCpuS();
  const bool fromLevel = options.path == SettlePath::kFromLevel;
  PhysicsBallCreation created =
      PhysicsBall::create(p, s, fromLevel ? Eigen::Vector2d::Zero() : z, options.criterion);
  PhysicsStatics out;
  if (!created.ok()) {
    out = failed(z, created.failure);
  } else if (!fromLevel) {
    out = rest(*created.ball, z, created.ball->startSettleS());
  } else if (const auto settled = moveAndSettle(*created.ball, z, options)) {
    out = rest(*created.ball, z, *settled);
  } else {
    out = failed(z, *created.ball->failure());
  }
  out.cpuS = threadCpuS() - cpu0;
  return out;
}

PhysicsFit fitPhysicsLinearMap(const model::Params& p, const PhysicsSettings& s,
                               const PhysicsFitOptions& options,
                               const model::FitProgressCallback& progress) {
  const double cpu0 = threadCpuS();
  const auto wall0 = std::chrono::steady_clock::now();
  PhysicsFit out;
  if (auto e = model::validate(p)) {
    out.fit.status = model::FitStatus::kInvalidParams;
    out.fit.error = *e;
    return out;
  }
  if (auto e = model::validate(options.grid)) {
    out.fit.status = model::FitStatus::kInvalidGrid;
    out.fit.error = *e;
    return out;
  }
  if (auto e = validate(s)) {
    out.fit.status = model::FitStatus::kInvalidParams;
    out.fit.error = *e;
    return out;
  }
  const std::vector<double> values = model::gridValues(options.grid);
  const int n = static_cast<int>(values.size());
  const int total = n * n;
  out.points.resize(static_cast<std::size_t>(total));
  // Row by row, back and forth, so that each input is one grid step from the last.
  std::vector<int> order;
  for (int i = 0; i < n; ++i) {
    for (int jj = 0; jj < n; ++jj) order.push_back(i * n + (i % 2 == 0 ? jj : n - 1 - jj));
  }
  std::unique_ptr<PhysicsBall> plant;
  int done = 0;
  for (const int index : order) {
    const Eigen::Vector2d z(values[index / n], values[index % n]);
    PhysicsStatics& point = out.points[static_cast<std::size_t>(index)];
    if (options.statics.path != SettlePath::kContinuation) {
      point = settlePhysics(p, s, z, options.statics);
    } else {
      const double cpuPoint = threadCpuS();
      if (!plant) {
        PhysicsBallCreation created = PhysicsBall::create(p, s, z, options.statics.criterion);
        if (created.ok()) {
          plant = std::move(created.ball);
          point = rest(*plant, z, plant->startSettleS());
        } else {
          point = failed(z, created.failure);
        }
      } else if (const auto settled = moveAndSettle(*plant, z, options.statics)) {
        point = rest(*plant, z, *settled);
      } else {
        // A broken plant starts again from the model at the next input.
        point = failed(z, *plant->failure());
        plant.reset();
      }
      point.cpuS = threadCpuS() - cpuPoint;
    }
    ++done;
    if (progress && !progress({model::FitStage::kSolvingGrid, done, total})) {
      out.fit.status = model::FitStatus::kCancelled;
      out.fit.inputs = total;
      out.fit.error = "cancelled after " + std::to_string(done) + " of " + std::to_string(total) +
                      " grid inputs";
      out.cpuS = threadCpuS() - cpu0;
      return out;
    }
  }
  std::vector<Eigen::Vector2d> u;
  std::vector<Eigen::Vector2d> Xc;
  for (const PhysicsStatics& point : out.points) {
    if (!point.ok) continue;
    u.push_back(point.u);
    Xc.push_back(point.Xc);
  }
  out.fit = model::fitLinearMapToPoints(u, Xc, total, progress);
  out.cpuS = threadCpuS() - cpu0;
  out.fit.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

}  // namespace ballcloth::device
