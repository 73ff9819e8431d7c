// The app's one fitter of the linear map Xc = k B u (docs/model.md section 4) for the current
// geometry. A fit runs on a background thread, newest request winning (LatestJob): a request while
// a fit runs cancels that fit, drops its result and fits the newest when it returns; cancel() stops
// the running fit and its (cancelled) result is reported. Progress (grid inputs solved) is read
// from the fit's counters at a fixed period, since the fit itself never posts to the UI thread.
//
// The fit function is injectable so that tests can hold a fit at a known point; it defaults to
// model::fitLinearMap. The ParametersPanel shows what this reports (connectFitService()).
#pragma once

#include <QObject>
#include <QTimer>
#include <functional>

#include "model/linear_map.h"
#include "model/params.h"
#include "widgets/common/latest_job.h"

namespace ballcloth::widgets {
class ParametersPanel;
}

namespace ballcloth::gui {

class FitService : public QObject {
  Q_OBJECT

 public:
  using FitFunction = std::function<model::LinearFit(const model::Params& p, const model::Grid& g,
                                                     const model::FitProgressCallback& progress)>;

  static constexpr int kProgressPollMs = 50;

  explicit FitService(QObject* parent = nullptr);
  explicit FitService(FitFunction fit, QObject* parent = nullptr);

  // A fit is running or waiting to start.
  bool fitting() const { return job_.busy(); }

 public slots:
  void request(const ballcloth::model::Params& p, const ballcloth::model::Grid& g);
  void cancel();

 signals:
  // A fit for p is on its way (it may wait for a running one to give up first).
  void started(const ballcloth::model::Params& p);
  void progress(int solved, int total);
  // Every fit that ends without being superseded: ok, failed or cancelled.
  void finished(const ballcloth::model::LinearFit& fit, const ballcloth::model::Params& p);
  // finished() without the cancelled ones: a cancel is the operator's own doing, failures and
  // new maps are news to the rest of the program.
  void fitted(const ballcloth::model::LinearFit& fit, const ballcloth::model::Params& p);

 private:
  struct Request {
    model::Params params;
    model::Grid grid;
  };

  void onDone(const Request& r, const model::LinearFit& fit);
  void reportProgress();

  FitFunction fit_;
  QTimer progressTimer_;
  // Last: dies first, cancelling a running fit, so no result reaches a destroyed member.
  widgets::LatestJob<Request, model::LinearFit> job_;
};

// Wires the panel's requests to the service and the service's reports to the panel.
void connectFitService(FitService& service, widgets::ParametersPanel& panel);

}  // namespace ballcloth::gui
