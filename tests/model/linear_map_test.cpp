#include "model/linear_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "model/equilibrium_solver.h"

namespace ballcloth::model {
namespace {

Params with(double a, double R) {
  Params p;
  p.a = a;
  p.R = R;
  return p;
}

struct Sample {
  Eigen::Vector2d u;
  Eigen::Vector2d Xc;
};

// Every grid input solved from cold (no continuation): the data the fit must reproduce.
std::vector<Sample> coldGrid(const Params& p) {
  const EquilibriumSolver solver(p);
  std::vector<Sample> out;
  for (double z1 : gridValues(Grid{})) {
    for (double z2 : gridValues(Grid{})) {
      const Equilibrium e = solver.solve({z1, z2});
      if (e.ok()) out.push_back({{z1, z2}, e.Xc});
    }
  }
  return out;
}

// An independent fit: for fixed column angles the best k is closed-form, so scan the angles on a
// grid and refine it around the best point, ten times finer each round.
LinearMap bruteForceFit(const std::vector<Sample>& data) {
  const auto evaluate = [&](double t1, double t2, double* kOut) {
    Eigen::Matrix2d B;
    B << std::cos(t1), std::cos(t2), std::sin(t1), std::sin(t2);
    double num = 0, den = 0;
    for (const Sample& s : data) {
      const Eigen::Vector2d Bu = B * s.u;
      num += Bu.dot(s.Xc);
      den += Bu.squaredNorm();
    }
    const double k = num / den;
    double sse = 0;
    for (const Sample& s : data) sse += (k * (B * s.u) - s.Xc).squaredNorm();
    *kOut = k;
    return sse;
  };
  double t1 = 0, t2 = 0, best = INFINITY, k = 0;
  double span = std::numbers::pi;
  Eigen::Vector2d centre(0, std::numbers::pi);
  for (int round = 0; round < 9; ++round) {
    for (int i = -20; i <= 20; ++i) {
      for (int j = -20; j <= 20; ++j) {
        double kij;
        const double a = centre[0] + span * i / 20, b = centre[1] + span * j / 20;
        const double sse = evaluate(a, b, &kij);
        if (kij > 0 && sse < best) {
          best = sse;
          t1 = a;
          t2 = b;
          k = kij;
        }
      }
    }
    centre = {t1, t2};
    span /= 10;
  }
  LinearMap m;
  m.k = k;
  m.B << std::cos(t1), std::cos(t2), std::sin(t1), std::sin(t2);
  return m;
}

TEST(FitLinearMap, BenchGridGivesThePapersB) {
  const LinearFit fit = fitLinearMap(Params{});
  ASSERT_TRUE(fit.ok) << fit.error;
  EXPECT_EQ(fit.inputs, 121);
  EXPECT_EQ(fit.solved, 121);
  Eigen::Matrix2d expected;
  expected << std::sqrt(3.0) / 2, -std::sqrt(3.0) / 2, 0.5, 0.5;
  EXPECT_LT((fit.map.B - expected).cwiseAbs().maxCoeff(), 0.005) << fit.map.B;
  EXPECT_NEAR(fit.map.B.col(0).norm(), 1.0, 1e-12);
  EXPECT_NEAR(fit.map.B.col(1).norm(), 1.0, 1e-12);
  EXPECT_GT(fit.map.k, 0.5);
  EXPECT_LT(fit.map.k, 1.0);
  EXPECT_GT(fit.rmseMm, 0.0);
  EXPECT_LT(fit.rmseMm, 2.0);
  EXPECT_GT(fit.seconds, 0.0);
}

// Levenberg-Marquardt on the continuation-solved grid against a brute-force fit on cold solves.
TEST(FitLinearMap, MatchesABruteForceFitOfColdSolves) {
  const Params p = with(90, 20);
  const LinearFit fit = fitLinearMap(p);
  ASSERT_TRUE(fit.ok);
  const std::vector<Sample> data = coldGrid(p);
  ASSERT_EQ(data.size(), 121u);
  const LinearMap ref = bruteForceFit(data);
  EXPECT_NEAR(fit.map.k, ref.k, 1e-6);
  EXPECT_LT((fit.map.B - ref.B).cwiseAbs().maxCoeff(), 1e-6);
  double sse = 0;
  for (const Sample& s : data) sse += (ref.forward(s.u) - s.Xc).squaredNorm();
  EXPECT_NEAR(fit.rmseMm, std::sqrt(sse / data.size()), 1e-6);
}

// docs/model.md 4.1: B is the same for every a and R; k grows with a and falls with R. (Where the
// anchors stand inside the ball's silhouette, a/sqrt(3) < R, k falls as a grows: with R = 30 it is
// least near a = sqrt(3) R = 52, so a below 75 is left out of the trend on purpose.)
TEST(FitLinearMap, BIsUniversalKGrowsWithAAndFallsWithR) {
  Eigen::Matrix2d expected;
  expected << std::sqrt(3.0) / 2, -std::sqrt(3.0) / 2, 0.5, 0.5;
  double kPrevA[3] = {0, 0, 0};
  for (double a : {75.0, 90.0, 105.0}) {
    double kPrevR = INFINITY;
    int r = 0;
    for (double R : {10.0, 20.0, 30.0}) {
      const LinearFit fit = fitLinearMap(with(a, R));
      ASSERT_TRUE(fit.ok) << fit.error;
      EXPECT_EQ(fit.solved, 121) << a << " " << R;
      EXPECT_LT((fit.map.B - expected).cwiseAbs().maxCoeff(), 0.01) << a << " " << R;
      EXPECT_LT(fit.map.k, kPrevR) << "k should fall with R at a = " << a;
      EXPECT_GT(fit.map.k, kPrevA[r]) << "k should grow with a at R = " << R;
      kPrevR = fit.map.k;
      kPrevA[r++] = fit.map.k;
    }
  }
  for (double R : {10.0, 30.0}) {
    const LinearFit small = fitLinearMap(with(35, R));
    ASSERT_TRUE(small.ok);
    EXPECT_EQ(small.solved, 121);
    EXPECT_LT((small.map.B - expected).cwiseAbs().maxCoeff(), 0.01);
  }
}

TEST(LinearMap, InverseUndoesForward) {
  LinearMap m;
  m.k = 0.72;
  m.B << 0.87, -0.86, 0.49, 0.51;
  const Eigen::Vector2d u(3, -17);
  EXPECT_LT((m.inverse(m.forward(u)) - u).norm(), 1e-12);
}

TEST(FitLinearMap, RefusesBadInput) {
  Params p;
  p.R = -1;
  LinearFit fit = fitLinearMap(p);
  EXPECT_FALSE(fit.ok);
  EXPECT_NE(fit.error.find("R (ball radius) must be > 0 mm"), std::string::npos);
  fit = fitLinearMap(Params{}, Grid{20, 3});
  EXPECT_FALSE(fit.ok);
  EXPECT_NE(fit.error.find("grid step 3 mm"), std::string::npos);
}

TEST(FitLinearMap, CountsInputsWithoutEquilibrium) {
  // +-60 mm of travel takes the bench beyond taut equilibria at the grid's corners.
  const LinearFit fit = fitLinearMap(Params{}, Grid{60, 12});
  ASSERT_TRUE(fit.ok) << fit.error;
  EXPECT_EQ(fit.inputs, 121);
  EXPECT_LT(fit.solved, 121);
  EXPECT_GT(fit.solved, 40);
}

TEST(FitLinearMap, ReportsEveryGridInputThenTheFittingStage) {
  const Grid g{20, 5};  // 9 x 9 inputs
  std::vector<FitProgress> calls;
  const LinearFit fit = fitLinearMap(Params{}, g, [&](const FitProgress& p) {
    calls.push_back(p);
    return true;
  });
  ASSERT_TRUE(fit.ok) << fit.error;
  EXPECT_EQ(fit.status, FitStatus::kOk);
  EXPECT_EQ(fit.inputs, 81);
  int gridCalls = 0;
  for (std::size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(calls[i].total, 81);
    if (calls[i].stage == FitStage::kSolvingGrid) {
      ++gridCalls;
      EXPECT_EQ(calls[i].solved, gridCalls) << "inputs are counted one by one, in order";
    } else {
      EXPECT_EQ(calls[i].solved, 81);
      EXPECT_EQ(gridCalls, 81) << "the map is fitted only after the whole grid";
    }
  }
  EXPECT_EQ(gridCalls, 81);
  ASSERT_FALSE(calls.empty());
  EXPECT_EQ(calls.back().stage, FitStage::kFittingMap);
  // The callback changes nothing in the result.
  const LinearFit plain = fitLinearMap(Params{}, g);
  EXPECT_EQ(plain.map.k, fit.map.k);
  EXPECT_EQ(plain.map.B, fit.map.B);
}

TEST(FitLinearMap, CancelStopsAtOnceAndSaysSo) {
  int calls = 0;
  const LinearFit fit = fitLinearMap(Params{}, Grid{}, [&](const FitProgress& p) {
    ++calls;
    return p.solved < 10;
  });
  EXPECT_FALSE(fit.ok);
  EXPECT_EQ(fit.status, FitStatus::kCancelled);
  EXPECT_EQ(calls, 10) << "no input is solved after the callback says stop";
  EXPECT_EQ(fit.error, "cancelled after 10 of 121 grid inputs");
  EXPECT_EQ(fit.map.k, 0.0) << "a cancelled fit has no map";
}

TEST(FitLinearMap, CancelDuringTheFittingStage) {
  const LinearFit fit = fitLinearMap(Params{}, Grid{}, [](const FitProgress& p) {
    return p.stage == FitStage::kSolvingGrid;
  });
  EXPECT_EQ(fit.status, FitStatus::kCancelled);
  EXPECT_EQ(fit.error, "cancelled after 121 of 121 grid inputs");
}

TEST(FitLinearMap, StatusNamesTheFailure) {
  Params p;
  p.R = -1;
  EXPECT_EQ(fitLinearMap(p).status, FitStatus::kInvalidParams);
  EXPECT_EQ(fitLinearMap(Params{}, Grid{20, 3}).status, FitStatus::kInvalidGrid);
}

}  // namespace
}  // namespace ballcloth::model
