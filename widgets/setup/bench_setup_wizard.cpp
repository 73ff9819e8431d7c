#include "widgets/setup/bench_setup_wizard.h"

#include "widgets/setup/ports_page.h"
#include "widgets/setup/servos_page.h"

namespace ballcloth::widgets {

BenchSetupWizard::BenchSetupWizard(BenchSetupContext& context, QWidget* parent)
    : QWizard(parent), context_(context) {
  setWindowTitle(tr("Bench set-up"));
  setModal(false);
  setWindowModality(Qt::NonModal);
  setWizardStyle(QWizard::ClassicStyle);
  setOption(QWizard::NoBackButtonOnStartPage, false);
  addSetupPage(new PortsPage(context_));
  addSetupPage(new ServosPage(context_));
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
