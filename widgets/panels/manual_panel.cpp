#include "widgets/panels/manual_panel.h"

#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSlider>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "widgets/common/model_text.h"

namespace ballcloth::widgets {
namespace {

// Slider ticks per mm: arrow keys and the wheel move by one tick, 0.1 mm, the fine step the
// servos resolve (0.015 mm per servo tick) comfortably.
constexpr int kTicksPerMm = 10;

}  // namespace

ManualPanel::ManualPanel(QWidget* parent) : QWidget(parent) {
  auto* grid = new QGridLayout;
  for (int i = 0; i < 2; ++i) {
    Row& row = rows_[static_cast<std::size_t>(i)];
    row.name = new QLabel(this);
    row.slider = new QSlider(Qt::Horizontal, this);
    row.slider->setSingleStep(1);
    row.slider->setPageStep(kTicksPerMm);
    row.slider->setTickPosition(QSlider::TicksBelow);
    row.slider->setTickInterval(5 * kTicksPerMm);
    row.slider->setObjectName(QStringLiteral("z%1Slider").arg(i + 1));
    row.spin = new QDoubleSpinBox(this);
    row.spin->setDecimals(1);
    row.spin->setSingleStep(0.1);
    row.spin->setSuffix(QStringLiteral(" mm"));
    row.spin->setAccelerated(true);
    row.spin->setKeyboardTracking(false);
    row.spin->setObjectName(QStringLiteral("z%1Spin").arg(i + 1));
    row.slider->installEventFilter(this);
    // The spin box's line edit receives its mouse events, so the double-click filter sits there.
    if (auto* edit = row.spin->findChild<QLineEdit*>()) edit->installEventFilter(this);
    grid->addWidget(row.name, i, 0);
    grid->addWidget(row.slider, i, 1);
    grid->addWidget(row.spin, i, 2);
    grid->setColumnStretch(1, 1);

    connect(row.slider, &QSlider::valueChanged, this, [this, i](int ticks) {
      if (!updating_) setComponent(i, static_cast<double>(ticks) / kTicksPerMm);
    });
    connect(row.spin, &QDoubleSpinBox::valueChanged, this, [this, i](double mm) {
      if (!updating_) setComponent(i, mm);
    });
  }

  xcLabel_ = new QLabel(this);
  zgLabel_ = new QLabel(this);
  statusLabel_ = new QLabel(this);
  statusLabel_->setWordWrap(true);
  statusLabel_->setObjectName(QStringLiteral("equilibriumStatus"));
  hintLabel_ = new QLabel(this);
  hintLabel_->setWordWrap(true);
  hintLabel_->setEnabled(false);  // drawn greyed: a hint, not a value
  for (QLabel* l : {xcLabel_, zgLabel_}) l->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(grid);
  layout->addWidget(xcLabel_);
  layout->addWidget(zgLabel_);
  layout->addWidget(statusLabel_);
  layout->addWidget(hintLabel_);
  layout->addStretch(1);

  setTravelMm(travelMm_);
  retranslate();
  solve();
}

void ManualPanel::setParams(const model::Params& p) {
  solver_ = model::EquilibriumSolver(p);
  lastOk_.reset();  // a warm start from another geometry is no help
  solve();
}

void ManualPanel::setTravelMm(double travelMm) {
  travelMm_ = std::max(0.1, travelMm);
  const int maxTicks = static_cast<int>(std::lround(travelMm_ * kTicksPerMm));
  updating_ = true;
  for (Row& row : rows_) {
    row.slider->setRange(-maxTicks, maxTicks);
    row.spin->setRange(-travelMm_, travelMm_);
  }
  updating_ = false;
  setInput(u_);
}

void ManualPanel::setInput(const Eigen::Vector2d& u) {
  for (int i = 0; i < 2; ++i) u_[i] = std::clamp(u[i], -travelMm_, travelMm_);
  updating_ = true;
  for (int i = 0; i < 2; ++i) {
    Row& row = rows_[static_cast<std::size_t>(i)];
    row.slider->setValue(static_cast<int>(std::lround(u_[i] * kTicksPerMm)));
    row.spin->setValue(u_[i]);
  }
  updating_ = false;
  solve();
  emit inputChanged(u_);
}

void ManualPanel::setComponent(int i, double zMm) {
  Eigen::Vector2d u = u_;
  u[i] = zMm;
  setInput(u);
}

void ManualPanel::solve() {
  eq_ = lastOk_ ? solver_.solve(u_, *lastOk_) : solver_.solve(u_);
  if (eq_.ok()) lastOk_ = eq_;
  showResult();
  emit equilibriumChanged(eq_);
}

void ManualPanel::showResult() {
  if (eq_.ok()) {
    xcLabel_->setText(tr("Contact point Xc = (%1, %2) mm, |Xc| = %3 mm")
                          .arg(eq_.Xc.x(), 0, 'f', 2)
                          .arg(eq_.Xc.y(), 0, 'f', 2)
                          .arg(eq_.Xc.norm(), 0, 'f', 2));
    zgLabel_->setText(tr("Ball centre height zG = %1 mm").arg(eq_.xG.z(), 0, 'f', 2));
    statusLabel_->setText(tr("Equilibrium found (%n iteration(s))", "", eq_.iterations));
    statusLabel_->setStyleSheet(QString());
  } else {
    xcLabel_->setText(tr("Contact point Xc = —"));
    zgLabel_->setText(tr("Ball centre height zG = —"));
    statusLabel_->setText(tr("No equilibrium: %1").arg(ModelText::noEquilibrium(eq_)));
    statusLabel_->setStyleSheet(QStringLiteral("color: #c62828; font-weight: bold;"));
  }
}

void ManualPanel::retranslate() {
  rows_[0].name->setText(tr("z1 (front left)"));
  rows_[1].name->setText(tr("z2 (front right)"));
  for (Row& row : rows_) {
    row.slider->setToolTip(tr("Fingertip height. Arrow keys and the wheel move 0.1 mm, "
                              "Page Up/Down 1 mm; double-click sets 0."));
    row.spin->setToolTip(row.slider->toolTip());
  }
  hintLabel_->setText(tr("Arrow keys / wheel: 0.1 mm steps. Double-click a control to zero it."));
  showResult();
}

bool ManualPanel::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::MouseButtonDblClick) {
    for (int i = 0; i < 2; ++i) {
      const Row& row = rows_[static_cast<std::size_t>(i)];
      if (watched == row.slider || watched->parent() == row.spin) {
        setComponent(i, 0.0);
        return true;
      }
    }
  }
  return QWidget::eventFilter(watched, event);
}

void ManualPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace ballcloth::widgets
