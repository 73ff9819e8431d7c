// The bench profile in use (device/hand/bench_profile.h) as the main window keeps it: opening one
// reads the file and lists the serial ports on a background thread (a busy disk or a slow USB
// enumeration never holds the UI thread), then puts it to use: its path in the settings, its
// fingertip calibration and geometry in the Parameters panel, its ports and bauds in the
// Connection panel (as the ProfilePorts rule says), its IMU bias and tilt for every serial hand,
// and its values as the starting point of the Bench set-up pages (benchContext()). The newest
// open wins; an older one still reading is dropped.
#pragma once

#include <QObject>
#include <QString>

#include "app/gui/bench_profile_binding.h"
#include "device/hand/imu_correction.h"
#include "widgets/common/latest_job.h"
#include "widgets/panels/connection_panel.h"
#include "widgets/setup/bench_setup_context.h"

namespace ballcloth::widgets {
class ParametersPanel;
}

namespace ballcloth::gui {

class AppSettings;

class ProfileController : public QObject {
  Q_OBJECT

 public:
  // What the opener wants done once the profile is in use (or could not be opened).
  enum class Then {
    kNothing,
    kConnect,       // connect the Connection panel's choice, with or without the profile
    kConnectBench,  // connect the bench hand with the profile; nothing when it did not open
  };

  struct Panels {
    widgets::ConnectionPanel* connection = nullptr;
    widgets::ParametersPanel* parameters = nullptr;
  };

  // settings and the panels must outlive this.
  ProfileController(AppSettings& settings, Panels panels, QObject* parent = nullptr);

  // Opens the profile at path in the background. quietIfMissing: a file that is not there is
  // passed over without a message (the profile remembered from last time, deleted since).
  void open(const QString& path, ProfilePorts ports, Then then, bool quietIfMissing = false);
  bool opening() const { return job_.busy(); }

  // The profile in use; empty: none.
  const QString& path() const { return path_; }
  // What the serial hand takes from it.
  const device::ImuCorrection& imuCorrection() const { return imuCorrection_; }
  // What the set-up pages share, from the profile in use; outlives the pages.
  widgets::BenchSetupContext& benchContext() { return benchContext_; }
  const widgets::BenchSetupContext& benchContext() const { return benchContext_; }

 signals:
  // For the status bar: the profile in use, or why it could not be opened.
  void message(const QString& text);
  // The open has ended; choice is the Connection panel's now, opened whether the profile is in use.
  void done(const widgets::ConnectionChoice& choice, Then then, bool opened);

 private:
  struct Request {
    QString path;
    widgets::ConnectionChoice base;
    ProfilePorts ports = ProfilePorts::kReplace;
    Then then = Then::kNothing;
    bool quietIfMissing = false;
  };

  void use(const Request& request, const ProfileOpen& open);

  AppSettings& settings_;
  Panels panels_;
  QString path_;
  device::ImuCorrection imuCorrection_;
  widgets::BenchSetupContext benchContext_;
  // Last: dies first, so no result arrives at the members above once they are gone.
  widgets::LatestJob<Request, ProfileOpen> job_;
};

}  // namespace ballcloth::gui
