#include "widgets/common/model_text.h"

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QLabel>
#include <QLocale>
#include <QTranslator>
#include <cmath>
#include <initializer_list>
#include <iterator>

#include "model/equilibrium_solver.h"
#include "tests/widgets/common/scoped_translator_support.h"
#include "widgets/panels/manual_panel.h"
#include "widgets/panels/spin_panel.h"

namespace ballcloth::widgets {
namespace {

// Stands in for the Japanese translation (refreshed from the sources at release): every string
// that goes through tr() comes back marked and upper-cased, so a text that reaches the screen
// without tr() is seen at once, whatever the .ts file holds today.
class MarkingTranslator : public QTranslator {
 public:
  QString translate(const char* context, const char* source, const char* = nullptr,
                    int = -1) const override {
    if (QByteArrayView(context) != "ballcloth::widgets::ModelText" &&
        QByteArrayView(context).indexOf("Panel") < 0) {
      return {};
    }
    return QStringLiteral("訳") + QString::fromUtf8(source).toUpper();
  }
  bool isEmpty() const override { return false; }
};

using Translated = ScopedTranslator<MarkingTranslator>;

model::NoEquilibriumReason reason(model::NoEquilibriumCode code, model::NoEquilibriumContext c) {
  model::NoEquilibriumReason r;
  r.code = code;
  r.context = c;
  r.anchor = 2;
  r.otherAnchor = 3;
  r.value = 0.25;
  r.valueMm = 301.0;
  r.limitMm = 300.0;
  r.XcMm = {1.5, -2.0};
  r.geometry = model::ReducedFailure::kLengthsUnmet;
  return r;
}

// Each code of the model has its own text here, and each goes through tr(): under the marking
// translator every text carries the mark (the formatters' switches have no default, so -Wswitch
// fails the build when a code is added without its text).
TEST(ModelText, EveryNoEquilibriumCodeAndContextIsTranslated) {
  for (model::NoEquilibriumCode code : model::kAllNoEquilibriumCodes) {
    for (model::NoEquilibriumContext c : model::kAllNoEquilibriumContexts) {
      const model::NoEquilibriumReason r = reason(code, c);
      const QString english = ModelText::noEquilibrium(r);
      if (code == model::NoEquilibriumCode::kNone && c == model::NoEquilibriumContext::kDirect) {
        EXPECT_TRUE(english.isEmpty());
        continue;
      }
      EXPECT_FALSE(english.isEmpty());
      Translated ja;
      const QString translated = ModelText::noEquilibrium(r);
      EXPECT_TRUE(translated.startsWith(QStringLiteral("訳"))) << translated.toStdString();
      if (code != model::NoEquilibriumCode::kNone) {
        EXPECT_GE(translated.count(QStringLiteral("訳")),
                  c == model::NoEquilibriumContext::kDirect ? 1 : 2)
            << "context and cause are both translated: " << translated.toStdString();
      }
    }
  }
  for (model::ReducedFailure f : model::kAllReducedFailures) {
    EXPECT_FALSE(ModelText::reducedFailure(f).isEmpty());
    Translated ja;
    EXPECT_TRUE(ModelText::reducedFailure(f).startsWith(QStringLiteral("訳")));
  }
}

// Without a translation the GUI's English is the CLI's, number for number.
TEST(ModelText, UntranslatedTextIsTheModelsEnglish) {
  for (model::NoEquilibriumCode code : model::kAllNoEquilibriumCodes) {
    if (code == model::NoEquilibriumCode::kInvalidParams) continue;  // the GUI says less
    for (model::NoEquilibriumContext c : model::kAllNoEquilibriumContexts) {
      const model::NoEquilibriumReason r = reason(code, c);
      EXPECT_EQ(ModelText::noEquilibrium(r).toStdString(), model::describe(r));
    }
  }
  const model::Equilibrium slack = model::EquilibriumSolver(model::Params{}).solve({60, 0});
  EXPECT_EQ(ModelText::noEquilibrium(slack).toStdString(), slack.reason);
}

// text(code) is not empty and comes through the translator, for every code.
template <class Code, class Text>
void expectEachTranslated(std::initializer_list<Code> codes, Text text) {
  for (Code code : codes) {
    EXPECT_FALSE(text(code).isEmpty()) << static_cast<int>(code);
    Translated ja;
    EXPECT_TRUE(text(code).startsWith(QStringLiteral("訳"))) << static_cast<int>(code);
  }
}

TEST(ModelText, EveryIdentificationRefusalIsTranslated) {
  using model::IdentificationRefusal;
  expectEachTranslated(
      {IdentificationRefusal::kTooFewSamples, IdentificationRefusal::kTooShort,
       IdentificationRefusal::kZ1Still, IdentificationRefusal::kZ2Still,
       IdentificationRefusal::kFingersTogether, IdentificationRefusal::kNoSpin,
       IdentificationRefusal::kCommandStill, IdentificationRefusal::kBadSamples},
      [](IdentificationRefusal code) { return ModelText::identificationRefusal(code, 0.5); });
}

TEST(ModelText, EverySpinWarningFitStatusAndExactPlanFailureIsTranslated) {
  using model::ExactInverseStatus;
  using model::ExactPlanStatus;
  using model::FitStatus;
  using model::SpinWarningCode;
  expectEachTranslated({SpinWarningCode::kExceedsTravel, SpinWarningCode::kBeyondLinearMap,
                        SpinWarningCode::kAmbiguousCycle, SpinWarningCode::kExceedsSpeed},
                       [](SpinWarningCode code) {
                         model::SpinWarning w;
                         w.code = code;
                         return ModelText::spinWarning(w);
                       });
  EXPECT_EQ(std::size(model::kAllSpinWarningCodes), 4u) << "add the new code above";
  const auto fitText = [](FitStatus s) {
    model::LinearFit fit;
    fit.status = s;
    return ModelText::fitStatus(fit);
  };
  expectEachTranslated({FitStatus::kInvalidParams, FitStatus::kInvalidGrid,
                        FitStatus::kTooFewSolved, FitStatus::kSolverFailed, FitStatus::kCancelled},
                       fitText);
  EXPECT_TRUE(fitText(FitStatus::kOk).isEmpty());
  expectEachTranslated({ExactPlanStatus::kInvalidInput, ExactPlanStatus::kNotPeriodic,
                        ExactPlanStatus::kInverseFailed, ExactPlanStatus::kInterpolationOff},
                       [](ExactPlanStatus s) {
                         model::ExactPlan plan;
                         plan.status = s;
                         return ModelText::exactPlan(plan);
                       });
  expectEachTranslated({ExactInverseStatus::kNotFinite, ExactInverseStatus::kBadStart,
                        ExactInverseStatus::kNoEquilibrium, ExactInverseStatus::kSingular,
                        ExactInverseStatus::kOutOfReach, ExactInverseStatus::kNoConvergence},
                       [](ExactInverseStatus s) {
                         model::ExactInverse inverse;
                         inverse.status = s;
                         return ModelText::exactInverse(inverse);
                       });
}

// Numbers as a person writes them, with the model's digits (model::numberText, mmText) and the
// default QLocale's decimal sign.
TEST(ModelText, NumbersAreShortAndInTheLocalesDigits) {
  EXPECT_EQ(ModelText::number(0.5), QStringLiteral("0.5"));
  EXPECT_EQ(ModelText::number(10.0), QStringLiteral("10"));
  EXPECT_EQ(ModelText::number(1.0234), QStringLiteral("1.02"));
  EXPECT_EQ(ModelText::number(1234.4), QStringLiteral("1234")) << "no group separator";
  EXPECT_EQ(ModelText::mm(29.014764), QStringLiteral("29.0"));
  EXPECT_EQ(ModelText::number(1.5e-7), QStringLiteral("1.5e-07"));
  const QLocale before;
  QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
  const QString half = ModelText::number(0.5);
  const QString travel = ModelText::mm(29.014764);
  const QString f = ModelText::number(1.0234);
  QLocale::setDefault(before);
  EXPECT_EQ(half, QStringLiteral("0,5"));
  EXPECT_EQ(travel, QStringLiteral("29,0"));
  EXPECT_EQ(f, QStringLiteral("1,02"));
}

// The spin panel's first plan is the default one: it fits; its one note is the linear range.
TEST(ModelText, TheSpinPanelsDefaultPlanFitsAndNotesOnlyTheLinearRange) {
  SpinPanel spin;
  spin.setLinearMap(model::LinearMap{0.72, model::idealB()}, 30.0);
  EXPECT_EQ(spin.plan().request.omegaDegPerS, 10.0);
  EXPECT_EQ(spin.plan().request.fHz, 0.5);
  EXPECT_TRUE(spin.plan().fits);
  ASSERT_EQ(spin.plan().warnings.size(), 1u);
  EXPECT_EQ(spin.plan().warnings.front().code, model::SpinWarningCode::kBeyondLinearMap);
  const auto* warning = spin.findChild<QLabel*>(QStringLiteral("spinWarning"));
  ASSERT_NE(warning, nullptr);
  EXPECT_TRUE(warning->text().contains(QStringLiteral("10.1"))) << warning->text().toStdString();
  EXPECT_EQ(spin.runPlan().spinDegPerS, 10.0);
}

// The panels word the model's data through ModelText, not its English strings.
TEST(ModelText, PanelsShowTheTranslatedReasonNotTheModelsEnglish) {
  Translated ja;
  ManualPanel manual;
  manual.setTravelMm(80.0);
  manual.setInput({60.0, 0.0});  // strand 1 would be slack
  ASSERT_FALSE(manual.equilibrium().ok());
  const auto* status = manual.findChild<QLabel*>(QStringLiteral("equilibriumStatus"));
  ASSERT_NE(status, nullptr);
  EXPECT_TRUE(status->text().contains(QStringLiteral("訳STRAND %1 WOULD BE SLACK").arg(1)))
      << status->text().toStdString();
  EXPECT_FALSE(status->text().contains(QString::fromStdString(manual.equilibrium().reason)));

  SpinPanel spin;
  spin.setLinearMap(model::LinearMap{0.72, model::idealB()}, 30.0);
  spin.setTarget(30.0, 1.1);  // C = 11.9 mm: beyond the linear map's range, and too fast
  ASSERT_FALSE(spin.plan().warnings.empty());
  const auto* warning = spin.findChild<QLabel*>(QStringLiteral("spinWarning"));
  ASSERT_NE(warning, nullptr);
  for (const model::SpinWarning& w : spin.plan().warnings) {
    EXPECT_FALSE(warning->text().contains(QString::fromStdString(model::describe(w))));
    EXPECT_TRUE(warning->text().contains(ModelText::spinWarning(w)))
        << warning->text().toStdString();
  }
  EXPECT_TRUE(warning->text().startsWith(QStringLiteral("訳")));
}

// Each spin request the planner refuses names its input in words, through tr().
TEST(ModelText, EverySpinRequestProblemIsTranslatedWithItsValue) {
  using P = model::SpinRequestProblem;
  const auto planFor = [](auto edit) {
    model::SpinRequest r;
    r.k = 0.72;
    r.omegaDegPerS = 10.0;
    edit(r);
    return model::planSpin(r);
  };
  const std::vector<std::pair<P, model::SpinPlan>> cases = {
      {P::kBallRadius, planFor([](model::SpinRequest& r) { r.R = -3.0; })},
      {P::kGain, planFor([](model::SpinRequest& r) { r.k = 0.0; })},
      {P::kOmegaNotFinite, planFor([](model::SpinRequest& r) { r.omegaDegPerS = NAN; })},
      {P::kOmegaNegative, planFor([](model::SpinRequest& r) { r.omegaDegPerS = -4.0; })},
      {P::kFrequency, planFor([](model::SpinRequest& r) { r.fHz = 0.0; })},
      {P::kTravel, planFor([](model::SpinRequest& r) { r.zLimitMm = -1.0; })},
      {P::kSpeed, planFor([](model::SpinRequest& r) { r.maxSpeedMmPerS = -5.0; })},
      {P::kMatrixB, planFor([](model::SpinRequest& r) { r.B.setZero(); })},
  };
  EXPECT_TRUE(ModelText::spinRequest(planFor([](model::SpinRequest&) {})).isEmpty());
  EXPECT_EQ(ModelText::spinRequest(cases[3].second),
            QStringLiteral("the target spin must be 0 or more (the clockwise circle spins the ball "
                           "counter-clockwise), got -4 deg/s"));
  Translated ja;
  for (const auto& [problem, plan] : cases) {
    EXPECT_FALSE(plan.ok);
    EXPECT_EQ(plan.problem, problem) << plan.error;
    EXPECT_TRUE(ModelText::spinRequest(plan).startsWith(QStringLiteral("訳")))
        << static_cast<int>(problem);
  }
}

TEST(ModelText, AClothSmallerThanTheFingertipsIsWordedWithBothSides) {
  model::Params p;
  EXPECT_TRUE(ModelText::params(p).isEmpty());
  p.A = 70.0;
  p.a = 75.0;
  ASSERT_TRUE(model::validate(p));
  EXPECT_EQ(ModelText::params(p),
            QStringLiteral("the cloth side A = 70.0 mm cannot hold the ball with the fingertip "
                           "spacing a = 75.0 mm: the cloth must be larger than the fingertip "
                           "triangle (A > a) to wrap the ball"));
  Translated ja;
  EXPECT_TRUE(ModelText::params(p).startsWith(QStringLiteral("訳")));
}

TEST(ModelText, EveryUnusableGeometryNamesItsFieldAndValue) {
  const model::Params good;
  std::vector<std::pair<model::Params, QString>> cases;
  auto with = [&](auto change, const char* english) {
    model::Params p = good;
    change(p);
    cases.emplace_back(p, QString::fromUtf8(english));
  };
  with([](model::Params& p) { p.a = 0.0; }, "the fingertip spacing a must be more than 0, got 0");
  with([](model::Params& p) { p.A = -5.0; }, "the cloth side A must be more than 0, got -5");
  with([](model::Params& p) { p.R = std::nan(""); },
       "the ball radius R must be a finite number, got nan");
  with([](model::Params& p) { p.massKg = 0.0; }, "the ball mass M must be more than 0, got 0");
  with([](model::Params& p) { p.gMPerS2 = -9.81; }, "gravity g must be more than 0, got -9.81");
  with([](model::Params& p) { p.z3 = INFINITY; },
       "the fixed fingertip height z3 must be a finite number, got inf");
  for (const auto& [p, english] : cases) {
    ASSERT_TRUE(model::checkParams(p));
    EXPECT_EQ(ModelText::params(p), english);
  }
  Translated ja;
  for (const auto& [p, english] : cases) {
    EXPECT_TRUE(ModelText::params(p).startsWith(QStringLiteral("訳訳")))
        << "the sentence and its field are both translated: " << english.toStdString();
  }
}

}  // namespace
}  // namespace ballcloth::widgets
