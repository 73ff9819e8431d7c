// Identification from recorded sessions for the GUI (docs/model.md section 11): the same
// device::identifySession() as `ballcloth-cli identify`, one session after the other on a
// background thread, so the UI thread never waits on the session files or the fit. The service
// keeps each session's result, which successful one is the identified model (the last that
// succeeded, until another is chosen), and whether the next runs plan with it (as `run
// --identified` does) or with the nominal model. Saving writes the CLI's `identify --out` file, also
// off the UI thread.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

#include "device/run/identified_model.h"
#include "device/run/session_identification.h"

namespace ballcloth::widgets {
class BackgroundTasks;
}

namespace ballcloth::gui {

// One session's outcome: the identification, or why the session could not be read or identified.
struct SessionIdentificationResult {
  QString dir;
  device::SessionIdentification identification;  // .ok, .error (English), .fit.refusal
  bool refused() const { return !identification.ok && !identification.fit.error.empty(); }
};

class IdentificationService : public QObject {
  Q_OBJECT

 public:
  explicit IdentificationService(QObject* parent = nullptr);

  // Identifies the session folders in turn, in the background; finished() when all are done. A
  // call while one is busy is refused (returns false).
  bool identify(const QStringList& dirs);
  bool busy() const { return busy_; }

  const std::vector<SessionIdentificationResult>& results() const { return results_; }
  // The result whose model is "the identified model"; -1 when none succeeded.
  int chosen() const { return chosen_; }
  // Makes results()[index] the identified model (must have succeeded); in use stays as it was.
  void choose(int index);
  const device::IdentifiedModel* model() const;

  // Whether the next runs plan with the identified model.
  bool inUse() const { return inUse_ && model(); }
  void setInUse(bool use);
  std::optional<device::IdentifiedModel> modelInUse() const;

  // Writes the identified model as `identify --out` does, in the background; saved() tells.
  void save(const QString& path);

 signals:
  void started(const QStringList& dirs);
  void finished();
  void modelInUseChanged();
  // error: the device layer's English naming the file, empty on success.
  void saved(const QString& path, const QString& error);

 private:
  widgets::BackgroundTasks* tasks_ = nullptr;
  std::vector<SessionIdentificationResult> results_;
  int chosen_ = -1;
  bool inUse_ = false;
  bool busy_ = false;
};

}  // namespace ballcloth::gui
