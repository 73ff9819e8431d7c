#include "app/gui/physics_fit_service.h"

#include <utility>

#include "widgets/panels/physics_fit_box.h"

namespace ballcloth::gui {

PhysicsFitService::PhysicsFitService(QObject* parent)
    : PhysicsFitService(
          [](const Request& r, const model::FitProgressCallback& progress) {
            device::PhysicsFitOptions options;
            options.grid = r.grid;
            return device::fitPhysicsLinearMap(r.params, r.settings, options, progress);
          },
          parent) {}

PhysicsFitService::PhysicsFitService(FitFunction fit, QObject* parent)
    : QObject(parent),
      job_(
          [fit = std::move(fit)](const Request& r, widgets::TaskProgress& progress) {
            return fit(r, [&progress](const model::FitProgress& at) {
              progress.set(at.solved, at.total);
              return !progress.cancelled();
            });
          },
          [this](const Request&, const device::PhysicsFit& fit) { onDone(fit); }) {
  progressTimer_.setInterval(kProgressPollMs);
  connect(&progressTimer_, &QTimer::timeout, this, &PhysicsFitService::reportProgress);
}

void PhysicsFitService::request(const Request& r) {
  job_.request(r);
  progressTimer_.start();
  emit started();
}

void PhysicsFitService::cancel() { job_.cancel(); }

void PhysicsFitService::onDone(const device::PhysicsFit& fit) {
  if (!job_.busy()) progressTimer_.stop();
  emit finished(fit.fit);
}

void PhysicsFitService::reportProgress() {
  const widgets::TaskProgress* p = job_.progress();
  if (p == nullptr || p->total() <= 0) return;
  emit progress(p->done(), p->total());
}

void connectPhysicsFitService(
    PhysicsFitService& service, widgets::PhysicsFitBox& box,
    std::function<PhysicsFitService::Request(const model::Grid& g)> requestFor) {
  using widgets::PhysicsFitBox;
  QObject::connect(&box, &PhysicsFitBox::fitRequested, &service,
                   [&service, requestFor = std::move(requestFor)](const model::Grid& g) {
                     service.request(requestFor(g));
                   });
  QObject::connect(&box, &PhysicsFitBox::fitCancelRequested, &service, &PhysicsFitService::cancel);
  QObject::connect(&service, &PhysicsFitService::started, &box, &PhysicsFitBox::showFitStarted);
  QObject::connect(&service, &PhysicsFitService::progress, &box, &PhysicsFitBox::showFitProgress);
  QObject::connect(&service, &PhysicsFitService::finished, &box, &PhysicsFitBox::showFitFinished);
}

}  // namespace ballcloth::gui
