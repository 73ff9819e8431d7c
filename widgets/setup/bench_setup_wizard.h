// The Bench set-up flow: a non-modal wizard over one BenchSetupContext, so the main window (and its
// e-stop) stays in reach while a person brings a bench up. Its pages are QWizardPage subclasses
// that read what earlier pages found from the context and write what they find; this class adds
// Ports, Servos, Fingertip zero, IMU and Save profile, and any later page is one addSetupPage()
// call. The Bench menu opens it at one page (openAt()), so each page also works on its own.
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

 signals:
  // The Save profile page wrote the profile to path.
  void profileSaved(const QString& path);

 private:
  BenchSetupContext& context_;
  int nextId_ = 0;
};

}  // namespace ballcloth::widgets
