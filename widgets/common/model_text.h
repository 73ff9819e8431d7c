// The model's messages in the operator's language. The model returns its reasons and caveats as
// codes with numbers (model/equilibrium_reason.h, model::SpinWarning, model::FitStatus) plus an
// English text for the CLI; these functions word the same data through tr(), so a translated UI
// (--lang ja) shows no English. Every code has a text here;
// tests/widgets/common/model_text_test.cpp checks that each one goes through the translator.
#pragma once

#include <QCoreApplication>
#include <QString>

#include "model/equilibrium.h"
#include "model/equilibrium_reason.h"
#include "model/exact_input_plan.h"
#include "model/identification.h"
#include "model/linear_map.h"
#include "model/spin_plan.h"

namespace ballcloth::widgets {

class ModelText {
  Q_DECLARE_TR_FUNCTIONS(ballcloth::widgets::ModelText)

 public:
  // Why there is no equilibrium, e.g. "strand 1 would be slack (tension -0.01 N)…".
  static QString noEquilibrium(const model::NoEquilibriumReason& why);
  // The reason of a failed solve; empty for an equilibrium.
  static QString noEquilibrium(const model::Equilibrium& eq) { return noEquilibrium(eq.why); }
  static QString reducedFailure(model::ReducedFailure f);
  static QString spinWarning(const model::SpinWarning& w);
  // Why a spin request has no plan (SpinPlan::problem); "" for a plan.
  static QString spinRequest(const model::SpinPlan& plan);
  // Why a geometry is not usable (model::checkParams()); "" when it is.
  static QString params(const model::Params& p);
  // "the ball radius R", as params() names a field.
  static QString paramsField(model::ParamsField f);
  // Why a fit did not succeed (cancelled, too few inputs, ...); "" for a good fit.
  static QString fitStatus(const model::LinearFit& fit);
  // k, B, the RMSE over the inputs solved and the time a fit took, on three lines.
  static QString linearFit(const model::LinearFit& fit);
  // Why an exact-inverse plan failed; "" for a good one.
  static QString exactPlan(const model::ExactPlan& plan);
  static QString exactInverse(const model::ExactInverse& inverse);
  // Why a session cannot be identified (model::IdentificationRefusal and its figure).
  static QString identificationRefusal(model::IdentificationRefusal code, double value);
  // A number as model::numberText writes it (the shortest form with the meaningful digits: 0.5,
  // 10, 1.02), in the default QLocale's digits and decimal sign.
  static QString number(double v);
  // A length in mm with one decimal (model::mmText), in the default QLocale: "29.0".
  static QString mm(double v);
};

}  // namespace ballcloth::widgets
