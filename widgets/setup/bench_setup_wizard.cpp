#include "widgets/setup/bench_setup_wizard.h"

#include <QStandardPaths>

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
