// The app's fitter of the physics bench's own linear map (device::fitPhysicsLinearMap: k and B
// fitted to where the MuJoCo ball comes to rest over a grid of inputs). Like FitService it runs on
// a background thread, newest request winning (LatestJob), and reads the grid inputs settled from
// the fit's counters at a fixed period; cancel() stops the running fit, whose (cancelled) result
// is reported. A physics fit settles every input, so it runs only when the operator asks for it
// (PhysicsFitBox); its map sits beside the model's and the planner keeps the model's.
//
// The fit function is injectable so that tests can hold the real fit at a known input; it defaults
// to device::fitPhysicsLinearMap over the request's grid.
#pragma once

#include <QObject>
#include <QTimer>
#include <functional>

#include "device/simulation/physics_settings.h"
#include "device/simulation/physics_statics.h"
#include "model/linear_map.h"
#include "model/params.h"
#include "widgets/common/latest_job.h"

namespace ballcloth::widgets {
class PhysicsFitBox;
}

namespace ballcloth::gui {

class PhysicsFitService : public QObject {
  Q_OBJECT

 public:
  struct Request {
    model::Params params;  // the bench's own geometry (device::benchParams)
    device::PhysicsSettings settings;
    model::Grid grid;
  };

  using FitFunction = std::function<device::PhysicsFit(const Request& r,
                                                       const model::FitProgressCallback& progress)>;

  static constexpr int kProgressPollMs = 50;

  explicit PhysicsFitService(QObject* parent = nullptr);
  explicit PhysicsFitService(FitFunction fit, QObject* parent = nullptr);

  // A fit is running or waiting to start.
  bool fitting() const { return job_.busy(); }

 public slots:
  void request(const ballcloth::gui::PhysicsFitService::Request& r);
  void cancel();

 signals:
  void started();
  void progress(int settled, int total);
  // Every fit that ends without being superseded: ok, failed or cancelled.
  void finished(const ballcloth::model::LinearFit& fit);

 private:
  void onDone(const device::PhysicsFit& fit);
  void reportProgress();

  QTimer progressTimer_;
  // Last: dies first, cancelling a running fit, so no result reaches a destroyed member.
  widgets::LatestJob<Request, device::PhysicsFit> job_;
};

// Wires the box's requests to the service (requestFor turns the chosen grid into a request for the
// bench in use) and the service's reports to the box.
void connectPhysicsFitService(
    PhysicsFitService& service, widgets::PhysicsFitBox& box,
    std::function<PhysicsFitService::Request(const model::Grid& g)> requestFor);

}  // namespace ballcloth::gui
