// The Bench set-up flow: a non-modal wizard over one BenchSetupContext, so the main window (and its
// e-stop) stays in reach while a person brings a bench up. Its pages are QWizardPage subclasses
// that read what earlier pages found from the context and write what they find; this class adds
// Ports, Servos, Fingertip zero, IMU and Save profile, and any later page is one addSetupPage()
// call. The Bench menu opens it at one page (openAt()), so each page also works on its own.
//
// Ports: a page opens the bench's ports only while it needs them. The Fingertip zero page keeps the
// servo bus open (and the torque on) between its steps; leaving that page, or closing the wizard,
// turns the torque off and frees the port, as releasePorts() does for the main window before it
// connects the bench hand. The other pages open and close a port per step.
#pragma once

#include <QWizard>

#include "widgets/setup/bench_setup_context.h"

namespace ballcloth::widgets {

class BenchSetupWizard : public QWizard {
  Q_OBJECT

 public:
  enum PageId { kPortsPage = 0, kServosPage = 1, kZeroPage = 2, kImuPage = 3, kSaveProfilePage = 4 };

  // context must outlive the wizard. The Save profile page offers profilePath, by default
  // defaultProfilePath().
  explicit BenchSetupWizard(BenchSetupContext& context, QWidget* parent = nullptr);
  BenchSetupWizard(BenchSetupContext& context, const QString& profilePath,
                   QWidget* parent = nullptr);

  // bench-profile.json beside the program's settings.
  static QString defaultProfilePath();

  // Appends page (the wizard takes it) after the pages already there; returns its id.
  int addSetupPage(QWizardPage* page);
  // Starts the flow at the page with id and shows the wizard, raised, without blocking.
  void openAt(int id);

  BenchSetupContext& context() { return context_; }

  // A page holds a bench port: a step running, or the zero page's open servo bus.
  bool holdsPorts() const;
  // Asks every page to let its ports go (a step under way finishes first); portsReleased() follows
  // once none holds one, at once (queued) when none does.
  void releasePorts();

 signals:
  // The Save profile page wrote the profile to path.
  void profileSaved(const QString& path);
  // After releasePorts(): no page holds a port any more.
  void portsReleased();

 protected:
  void hideEvent(QHideEvent* event) override;

 private:
  void checkReleased();

  BenchSetupContext& context_;
  int nextId_ = 0;
  int lastId_ = -1;
  bool releasing_ = false;  // releasePorts() asked, portsReleased() not yet emitted
};

}  // namespace ballcloth::widgets
