#include "widgets/panels/physics_fit_box.h"

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QStringList>
#include <QVBoxLayout>

#include "widgets/common/model_text.h"

namespace ballcloth::widgets {
namespace {

// The grid steps offered, coarse first: 10 mm gives 5 x 5 inputs over +-20 mm, 4 mm the bench's
// 11 x 11; each input settles the physics ball.
constexpr double kGridSteps[] = {10.0, 4.0};

int inputs(double step) {
  model::Grid g;
  g.step = step;
  const auto n = static_cast<int>(model::gridValues(g).size());
  return n * n;
}

}  // namespace

PhysicsFitBox::PhysicsFitBox(QWidget* parent) : QGroupBox(parent) {
  setObjectName(QStringLiteral("physicsFit"));
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  note_->setObjectName(QStringLiteral("physicsFitNote"));
  grid_ = new QComboBox(this);
  grid_->setObjectName(QStringLiteral("physicsFitGrid"));
  for (double step : kGridSteps) grid_->addItem(QString(), step);
  fitButton_ = new QPushButton(this);
  fitButton_->setObjectName(QStringLiteral("physicsFitButton"));
  connect(fitButton_, &QPushButton::clicked, this, &PhysicsFitBox::requestFit);
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("physicsFitProgress"));
  progress_->setRange(0, 0);  // busy until the fit reports its grid size
  cancel_ = new QPushButton(this);
  cancel_->setObjectName(QStringLiteral("physicsFitCancel"));
  connect(cancel_, &QPushButton::clicked, this, &PhysicsFitBox::cancelFit);
  result_ = new QLabel(this);
  result_->setObjectName(QStringLiteral("physicsFitResult"));
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  result_->setWordWrap(true);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("physicsFitStatus"));
  status_->setWordWrap(true);

  auto* ask = new QHBoxLayout;
  ask->addWidget(grid_);
  ask->addWidget(fitButton_);
  ask->addStretch(1);
  auto* running = new QHBoxLayout;
  running->addWidget(progress_, 1);
  running->addWidget(cancel_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(note_);
  layout->addLayout(ask);
  layout->addWidget(result_);
  layout->addWidget(status_);
  layout->addLayout(running);
  retranslate();
}

model::Grid PhysicsFitBox::grid() const {
  model::Grid g;
  g.step = grid_->currentData().toDouble();
  return g;
}

void PhysicsFitBox::setAvailable(bool available) {
  available_ = available;
  refresh();
}

void PhysicsFitBox::requestFit() {
  if (!available_ || fitting_) return;
  emit fitRequested(grid());
}

void PhysicsFitBox::cancelFit() {
  if (!fitting_ || cancelRequested_) return;
  cancelRequested_ = true;
  emit fitCancelRequested();
  refresh();
}

void PhysicsFitBox::showFitStarted() {
  fitting_ = true;
  cancelRequested_ = false;
  progress_->setRange(0, 0);
  refresh();
}

void PhysicsFitBox::showFitProgress(int solved, int total) {
  if (!fitting_ || total <= 0) return;
  progress_->setRange(0, total);
  progress_->setValue(solved);
}

void PhysicsFitBox::showFitFinished(const model::LinearFit& fit) {
  fitting_ = false;
  cancelRequested_ = false;
  if (fit.ok) {
    fit_ = fit;
    lastFailure_.reset();
  } else {
    lastFailure_ = fit;
  }
  refresh();
}

void PhysicsFitBox::refresh() {
  fitButton_->setEnabled(available_ && !fitting_);
  grid_->setEnabled(!fitting_);
  progress_->setVisible(fitting_);
  cancel_->setVisible(fitting_);
  cancel_->setEnabled(fitting_ && !cancelRequested_);
  if (fitting_) progress_->setFormat(tr("%v of %m inputs settled"));
  result_->setText(fit_ ? ModelText::linearFit(*fit_) : tr("No physics fit yet."));
  QStringList status;
  if (fitting_) {
    status << tr("Settling the physics ball at each grid input…");
  } else if (lastFailure_) {
    status << (lastFailure_->status == model::FitStatus::kCancelled
                   ? ModelText::fitStatus(*lastFailure_)
                   : tr("Physics fit failed: %1").arg(ModelText::fitStatus(*lastFailure_)));
  }
  if (!available_) status << tr("Connect the simulated hand with the physics bench to fit on it.");
  status_->setText(status.join(QLatin1Char('\n')));
  status_->setVisible(!status.isEmpty());
}

void PhysicsFitBox::retranslate() {
  setTitle(tr("Linear map on the physics bench"));
  note_->setText(
      tr("k and B fitted to where the physics ball comes to rest: a model, not data. "
         "The planner keeps the model's map."));
  for (int i = 0; i < grid_->count(); ++i) {
    const double step = grid_->itemData(i).toDouble();
    grid_->setItemText(i, step > kGridSteps[1] ? tr("Coarse grid (%1 inputs)").arg(inputs(step))
                                               : tr("Bench grid (%1 inputs)").arg(inputs(step)));
  }
  fitButton_->setText(tr("Fit on the physics bench"));
  cancel_->setText(tr("Cancel"));
  refresh();
}

void PhysicsFitBox::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QGroupBox::changeEvent(event);
}

}  // namespace ballcloth::widgets
