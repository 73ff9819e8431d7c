// Routes what the hand reports to the views, and decides which source they follow: the Manual
// panel's slider model while the operator moves the sliders (manual mode, no run, no replay), else
// the hand's rows through the LiveModel (the one interpretation of the rows: docs/model.md
// section 5). When nothing runs it shows the planned reference orbit of the Spin or Orbit panel.
//
// One reset path: a new hand, a new run and a replay seek each forget the history of the LiveModel
// and clear both plots, through resetViews(). The main window creates it and wires nothing of it.
#pragma once

#include <QObject>
#include <vector>

#include "app/gui/live_model.h"
#include "device/recording/session_row.h"
#include "model/params.h"

namespace ballcloth::widgets {
class ClothView;
class OrbitPlot;
class TimePlots;
}  // namespace ballcloth::widgets

namespace ballcloth::gui {

class ControlDock;
class HandController;
class RunLauncher;

class ViewRouter : public QObject {
  Q_OBJECT

 public:
  struct Views {
    widgets::ClothView* view = nullptr;
    widgets::OrbitPlot* orbitPlot = nullptr;
    widgets::TimePlots* timePlots = nullptr;
  };

  static constexpr int kPlannedReferencePoints = 240;

  // controller, dock, launcher and the views must outlive the router.
  ViewRouter(HandController& controller, const ControlDock& dock, const RunLauncher& launcher,
             Views views, const model::Params& params, QObject* parent = nullptr);

  // The geometry the LiveModel interprets rows with and the 3-D view draws the ball with.
  void setParams(const model::Params& p);
  // Time of the sample the views show (0 before the first), for stepping a replay back.
  double shownTimeS() const;
  // Whether the views follow the Manual panel's sliders rather than the hand.
  bool followsSlider() const;

 private:
  void resetViews();
  void onRunStarted();
  void onRows(const std::vector<device::SessionRow>& rows, bool hasReference);
  void followSlider();
  void showPlannedReference();

  HandController& controller_;
  const ControlDock& dock_;
  const RunLauncher& launcher_;
  Views views_;
  LiveModel live_;
};

}  // namespace ballcloth::gui
