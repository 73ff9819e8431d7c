#include "app/gui/fit_service.h"

#include <utility>

#include "widgets/panels/parameters_panel.h"

namespace ballcloth::gui {

FitService::FitService(QObject* parent)
    : FitService(
          [](const model::Params& p, const model::Grid& g,
             const model::FitProgressCallback& progress) {
            return model::fitLinearMap(p, g, progress);
          },
          parent) {}

FitService::FitService(FitFunction fit, QObject* parent)
    : QObject(parent),
      fit_(std::move(fit)),
      job_(
          [fit = fit_](const Request& r, widgets::TaskProgress& progress) {
            return fit(r.params, r.grid, [&progress](const model::FitProgress& at) {
              progress.set(at.solved, at.total);
              return !progress.cancelled();
            });
          },
          [this](const Request& r, model::LinearFit fit) { onDone(r, fit); }) {
  progressTimer_.setInterval(kProgressPollMs);
  connect(&progressTimer_, &QTimer::timeout, this, &FitService::reportProgress);
}

void FitService::request(const model::Params& p, const model::Grid& g) {
  job_.request(Request{p, g});
  progressTimer_.start();
  emit started(p);
}

void FitService::cancel() { job_.cancel(); }

void FitService::onDone(const Request& r, const model::LinearFit& fit) {
  if (!job_.busy()) progressTimer_.stop();
  emit finished(fit, r.params);
  if (fit.status != model::FitStatus::kCancelled) emit fitted(fit, r.params);
}

void FitService::reportProgress() {
  const widgets::TaskProgress* p = job_.progress();
  if (p == nullptr || p->total() <= 0) return;
  emit progress(p->done(), p->total());
}

void connectFitService(FitService& service, widgets::ParametersPanel& panel) {
  using widgets::ParametersPanel;
  QObject::connect(&panel, &ParametersPanel::fitRequested, &service, &FitService::request);
  QObject::connect(&panel, &ParametersPanel::fitCancelRequested, &service, &FitService::cancel);
  QObject::connect(&service, &FitService::started, &panel, &ParametersPanel::showFitStarted);
  QObject::connect(&service, &FitService::progress, &panel, &ParametersPanel::showFitProgress);
  QObject::connect(&service, &FitService::finished, &panel, &ParametersPanel::showFitFinished);
}

}  // namespace ballcloth::gui
