#include "app/gui/control_dock.h"

#include <QEvent>
#include <QGroupBox>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QStyle>
#include <QTabBar>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>

#include "widgets/panels/connection_panel.h"
#include "widgets/panels/manual_panel.h"
#include "widgets/panels/orbit_panel.h"
#include "widgets/panels/parameters_panel.h"
#include "widgets/panels/physics_fit_box.h"
#include "widgets/panels/run_control.h"
#include "widgets/panels/spin_panel.h"
#include "widgets/panels/sweep_panel.h"

namespace ballcloth::gui {
namespace {

constexpr int kMargin = 4;

// Vertical scrolling only: a page is never cut at the side, the dock grows to its width instead.
QScrollArea* scrolled(QWidget* w) {
  auto* area = new QScrollArea;
  area->setWidget(w);
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  area->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  return area;
}

}  // namespace

ControlDock::ControlDock(QWidget* parent) : QDockWidget(parent) {
  setObjectName(QStringLiteral("controlsDock"));
  setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);

  runControl_ = new widgets::RunControl;
  manual_ = new widgets::ManualPanel;
  spin_ = new widgets::SpinPanel;
  orbit_ = new widgets::OrbitPanel;
  connection_ = new widgets::ConnectionPanel;
  parameters_ = new widgets::ParametersPanel;
  physicsFit_ = new widgets::PhysicsFitBox;
  sweep_ = new widgets::SweepPanel;

  // Connection and parameters are both set up before a run: one page, connection first.
  auto* setup = new QWidget;
  connectionBox_ = new QGroupBox;
  auto* boxLayout = new QVBoxLayout(connectionBox_);
  boxLayout->setContentsMargins(0, 0, 0, 0);
  boxLayout->addWidget(connection_);
  auto* setupLayout = new QVBoxLayout(setup);
  setupLayout->setContentsMargins(0, 0, 0, 0);
  setupLayout->addWidget(connectionBox_);
  setupLayout->addWidget(parameters_);
  setupLayout->addWidget(physicsFit_);
  setupLayout->addStretch(1);

  tabs_ = new QTabWidget;
  tabs_->setObjectName(QStringLiteral("modeTabs"));
  tabs_->setUsesScrollButtons(false);
  tabs_->setElideMode(Qt::ElideNone);
  tabs_->addTab(scrolled(manual_), QString());
  tabs_->addTab(scrolled(spin_), QString());
  tabs_->addTab(scrolled(orbit_), QString());
  tabs_->addTab(scrolled(setup), QString());
  tabs_->addTab(scrolled(sweep_), QString());

  controls_ = std::make_unique<QWidget>();
  auto* layout = new QVBoxLayout(controls_.get());
  layout->setContentsMargins(kMargin, kMargin, kMargin, kMargin);
  layout->setSpacing(kMargin);
  layout->addWidget(runControl_);  // above the tabs: the emergency stop never scrolls away
  layout->addWidget(tabs_, 1);
  runSummary_ = new QLabel;
  runSummary_->setObjectName(QStringLiteral("runSummary"));
  runSummary_->setWordWrap(true);
  runSummary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  runSummary_->hide();
  layout->addWidget(runSummary_);
  setWidget(controls_.get());

  connect(tabs_, &QTabWidget::currentChanged, this, [this](int index) {
    if (index < 0 || index > static_cast<int>(Page::kOrbit)) {  // Setup, Experiments: no mode
      return;
    }
    const auto m = static_cast<RunMode>(index);
    if (m == mode_) {
      return;
    }
    mode_ = m;
    emit modeChanged(m);
  });
  retranslate();
}

void ControlDock::setMode(RunMode m) { tabs_->setCurrentIndex(static_cast<int>(m)); }

void ControlDock::showPage(Page page) { tabs_->setCurrentIndex(static_cast<int>(page)); }

void ControlDock::fitWidthToContents() {
  // The widest page (with room for its vertical scroll bar) or the whole tab bar, whichever is
  // wider: so nothing is cut at the side and the tab bar needs no scroll buttons.
  int pages = 0;
  for (int i = 0; i < tabs_->count(); ++i) {
    const auto* area = static_cast<QScrollArea*>(tabs_->widget(i));
    pages = std::max(pages, area->widget()->minimumSizeHint().width());
  }
  pages += style()->pixelMetric(QStyle::PM_ScrollBarExtent) + 2 * kMargin + 4;
  const int bar = tabs_->tabBar()->sizeHint().width() + 2 * kMargin + 4;
  setMinimumWidth(std::max({pages, bar, runControl_->minimumSizeHint().width() + 2 * kMargin}));
}

void ControlDock::retranslate() {
  setWindowTitle(tr("Control"));
  tabs_->setTabText(static_cast<int>(Page::kManual), tr("Manual"));
  tabs_->setTabText(static_cast<int>(Page::kSpin), tr("Spin"));
  tabs_->setTabText(static_cast<int>(Page::kOrbit), tr("Orbit"));
  tabs_->setTabText(static_cast<int>(Page::kSetup), tr("Setup"));
  tabs_->setTabToolTip(static_cast<int>(Page::kSetup),
                       tr("Connection, geometry, linear map and servo calibration"));
  tabs_->setTabText(static_cast<int>(Page::kExperiments), tr("Experiments"));
  tabs_->setTabToolTip(static_cast<int>(Page::kExperiments),
                       tr("Spin-rate sweep on the simulated bench, with its plots"));
  connectionBox_->setTitle(tr("Connection"));
  // The panels retranslate on the same event, in no set order: measure once they all have.
  QTimer::singleShot(0, this, &ControlDock::fitWidthToContents);
  fitWidthToContents();
}

void ControlDock::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    retranslate();
  }
  QDockWidget::changeEvent(event);
}

void ControlDock::showRunSummary(const QString& text) {
  runSummary_->setText(text);
  runSummary_->setVisible(!text.isEmpty());
}

}  // namespace ballcloth::gui
