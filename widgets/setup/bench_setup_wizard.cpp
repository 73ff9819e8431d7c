#include "widgets/setup/bench_setup_wizard.h"

#include <QHideEvent>
#include <QStandardPaths>
#include <QTimer>

#include "widgets/setup/fingertip_zero_page.h"
#include "widgets/setup/imu_setup_page.h"
#include "widgets/setup/ports_page.h"
#include "widgets/setup/save_profile_page.h"
#include "widgets/setup/servos_page.h"

namespace ballcloth::widgets {

BenchSetupWizard::BenchSetupWizard(BenchSetupContext& context, QWidget* parent)
    : BenchSetupWizard(context, defaultProfilePath(), parent) {}

QString BenchSetupWizard::defaultProfilePath() {
  return QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation) +
         QStringLiteral("/bench-profile.json");
}

BenchSetupWizard::BenchSetupWizard(BenchSetupContext& context, const QString& profilePath,
                                   QWidget* parent)
    : QWizard(parent), context_(context) {
  setWindowTitle(tr("Bench set-up"));
  setModal(false);
  setWindowModality(Qt::NonModal);
  setWizardStyle(QWizard::ClassicStyle);
  setOption(QWizard::NoBackButtonOnStartPage, false);
  addSetupPage(new PortsPage(context_));
  addSetupPage(new ServosPage(context_));
  addSetupPage(new FingertipZeroPage(context_));
  addSetupPage(new ImuSetupPage(context_));
  auto* save = new SaveProfilePage(context_, profilePath);
  connect(save, &SaveProfilePage::saved, this, &BenchSetupWizard::profileSaved);
  addSetupPage(save);

  auto* zero = static_cast<FingertipZeroPage*>(page(kZeroPage));
  // Leaving the zero page lets the fingertips and the servo bus go.
  connect(this, &QWizard::currentIdChanged, this, [this, zero](int id) {
    if (lastId_ == kZeroPage && id != kZeroPage) zero->releasePort();
    lastId_ = id;
  });
  connect(zero, &FingertipZeroPage::stepFinished, this, &BenchSetupWizard::checkReleased);
  connect(zero, &FingertipZeroPage::portReleased, this, &BenchSetupWizard::checkReleased);
  connect(static_cast<ServosPage*>(page(kServosPage)), &ServosPage::jobFinished, this,
          &BenchSetupWizard::checkReleased);
  connect(static_cast<ImuSetupPage*>(page(kImuPage)), &ImuSetupPage::stepFinished, this,
          &BenchSetupWizard::checkReleased);
}

bool BenchSetupWizard::holdsPorts() const {
  return static_cast<const FingertipZeroPage*>(page(kZeroPage))->holdsPort() ||
         static_cast<const ServosPage*>(page(kServosPage))->busy() ||
         static_cast<const ImuSetupPage*>(page(kImuPage))->busy();
}

void BenchSetupWizard::releasePorts() {
  releasing_ = true;
  static_cast<FingertipZeroPage*>(page(kZeroPage))->releasePort();
  // Queued: the caller hears of it after it has returned, as when a step must finish first.
  QTimer::singleShot(0, this, &BenchSetupWizard::checkReleased);
}

void BenchSetupWizard::checkReleased() {
  if (!releasing_ || holdsPorts()) return;
  releasing_ = false;
  emit portsReleased();
}

void BenchSetupWizard::hideEvent(QHideEvent* event) {
  QWizard::hideEvent(event);
  // Closed (not minimised): nothing of the wizard needs a port until it is opened again.
  if (!event->spontaneous()) static_cast<FingertipZeroPage*>(page(kZeroPage))->releasePort();
}

int BenchSetupWizard::addSetupPage(QWizardPage* page) {
  const int id = nextId_++;
  setPage(id, page);
  return id;
}

void BenchSetupWizard::openAt(int id) {
  if (page(id) == nullptr) id = kPortsPage;
  setStartId(id);
  restart();
  show();
  raise();
  activateWindow();
}

}  // namespace ballcloth::widgets
