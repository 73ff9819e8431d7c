#include "widgets/panels/sweep_panel.h"

#include <QComboBox>
#include <QDesktopServices>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QUrl>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "device/simulation/bench_model.h"

namespace ballcloth::widgets {
namespace {

// The figures as drawn for the panel are wider than the dock; below this they are not shrunk.
constexpr int kMinFigureWidthPx = 120;

QString paperTargetsText() {
  QStringList parts;
  for (double w : device::paperSweepTargets()) parts << QString::number(w, 'g', 3);
  return parts.join(QStringLiteral(", "));
}

QLabel* figureLabel(const char* name, QWidget* parent) {
  auto* label = new QLabel(parent);
  label->setObjectName(QString::fromLatin1(name));
  label->setAlignment(Qt::AlignCenter);
  // The figure follows the panel's width and never widens the dock.
  label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  return label;
}

}  // namespace

SweepPanel::SweepPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("sweepPanel"));
  targets_ = new QLineEdit(paperTargetsText(), this);
  targets_->setObjectName(QStringLiteral("sweepTargets"));
  repeats_ = new QSpinBox(this);
  repeats_->setObjectName(QStringLiteral("sweepRepeats"));
  repeats_->setRange(1, 50);
  repeats_->setValue(3);  // as ballcloth-cli sweep --repeats
  f_ = new QDoubleSpinBox(this);
  f_->setObjectName(QStringLiteral("sweepF"));
  f_->setRange(0.05, 10.0);  // validate(SweepRequest): (0, 10] Hz
  f_->setDecimals(2);
  f_->setSingleStep(0.05);
  f_->setValue(device::SweepRequest{}.fHz);
  f_->setSuffix(QStringLiteral(" Hz"));
  cycles_ = new QSpinBox(this);
  cycles_->setObjectName(QStringLiteral("sweepCycles"));
  cycles_->setRange(1, 100);
  cycles_->setValue(device::SweepRequest{}.cycles);
  loops_ = new QComboBox(this);
  loops_->setObjectName(QStringLiteral("sweepLoops"));
  for (int i = 0; i < 3; ++i) loops_->addItem(QString());  // SweepLoops order: off, on, both
  bench_ = new QComboBox(this);
  bench_->setObjectName(QStringLiteral("sweepBench"));
  for (const std::string& name : device::benchPresetNames()) {
    bench_->addItem(QString(), QString::fromStdString(name));
  }
  folder_ = new QLineEdit(this);
  folder_->setObjectName(QStringLiteral("sweepFolder"));
  targetsLabel_ = new QLabel(this);
  repeatsLabel_ = new QLabel(this);
  fLabel_ = new QLabel(this);
  cyclesLabel_ = new QLabel(this);
  loopsLabel_ = new QLabel(this);
  benchLabel_ = new QLabel(this);
  folderLabel_ = new QLabel(this);
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  start_ = new QPushButton(this);
  start_->setObjectName(QStringLiteral("sweepStart"));
  cancel_ = new QPushButton(this);
  cancel_->setObjectName(QStringLiteral("sweepCancel"));
  cancel_->setEnabled(false);
  openFolder_ = new QPushButton(this);
  openFolder_->setObjectName(QStringLiteral("sweepOpenFolder"));
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("sweepProgress"));
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_->setTextVisible(true);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("sweepStatus"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  radiusPlot_ = figureLabel("sweepRadiusPlot", this);
  spinPlot_ = figureLabel("sweepSpinPlot", this);

  auto* form = new QFormLayout;
  form->addRow(targetsLabel_, targets_);
  form->addRow(repeatsLabel_, repeats_);
  form->addRow(fLabel_, f_);
  form->addRow(cyclesLabel_, cycles_);
  form->addRow(loopsLabel_, loops_);
  form->addRow(benchLabel_, bench_);
  auto* folderRow = new QHBoxLayout;
  folderRow->addWidget(folder_, 1);
  folderRow->addWidget(openFolder_);
  form->addRow(folderLabel_, folderRow);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(start_);
  buttons->addWidget(cancel_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(note_);
  layout->addLayout(buttons);
  layout->addWidget(progress_);
  layout->addWidget(status_);
  layout->addWidget(radiusPlot_);
  layout->addWidget(spinPlot_);
  layout->addStretch(1);

  connect(start_, &QPushButton::clicked, this, [this] {
    if (auto s = start()) emit startRequested(*s);
  });
  connect(cancel_, &QPushButton::clicked, this, &SweepPanel::cancelRequested);
  connect(openFolder_, &QPushButton::clicked, this, [this] {
    const QString folder = lastSweep_.isEmpty() ? outputFolder() : lastSweep_;
    QDesktopServices::openUrl(QUrl::fromLocalFile(folder));
  });
  retranslate();
}

std::optional<SweepStart> SweepPanel::start() {
  SweepStart s;
  const QLocale locale;
  for (const QString& part : targets_->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
    const QString entry = part.trimmed();
    if (entry.isEmpty()) continue;  // "1, , 2" and a trailing comma
    bool ok = false;
    double w = QLocale::c().toDouble(entry, &ok);
    if (!ok) w = locale.toDouble(entry, &ok);
    if (!ok || !std::isfinite(w) || !(w > 0.0)) {
      setStatus(tr("Targets: \"%1\" is not a rate above 0 deg/s.").arg(entry));
      return std::nullopt;
    }
    s.request.targetsDegPerS.push_back(w);
  }
  if (s.request.targetsDegPerS.empty()) {
    setStatus(tr("Targets: give at least one rate in deg/s, separated by commas."));
    return std::nullopt;
  }
  if (outputFolder().trimmed().isEmpty()) {
    setStatus(tr("Output folder: give a folder for the sweeps."));
    return std::nullopt;
  }
  s.request.repeats = repeats_->value();
  s.request.fHz = f_->value();
  s.request.cycles = cycles_->value();
  s.request.loops = static_cast<device::SweepLoops>(std::max(0, loops_->currentIndex()));
  s.benchPreset = bench_->currentData().toString().toStdString();
  return s;
}

void SweepPanel::setTargets(const QString& commaSeparated) { targets_->setText(commaSeparated); }
void SweepPanel::setRepeats(int repeats) { repeats_->setValue(repeats); }
void SweepPanel::setCycles(int cycles) { cycles_->setValue(cycles); }
void SweepPanel::setLoops(device::SweepLoops loops) {
  loops_->setCurrentIndex(static_cast<int>(loops));
}
void SweepPanel::setBenchPreset(const QString& name) {
  const int i = bench_->findData(name);
  if (i >= 0) bench_->setCurrentIndex(i);
}

QString SweepPanel::outputFolder() const { return folder_->text(); }
void SweepPanel::setOutputFolder(const QString& folder) { folder_->setText(folder); }
void SweepPanel::setLastSweepFolder(const QString& folder) { lastSweep_ = folder; }

device::SweepPlotText SweepPanel::plotText() const {
  device::SweepPlotText t;
  t.radiusTitle = tr("Spin-rate sweep: contact circle radius").toStdString();
  t.spinTitle = tr("Spin-rate sweep: spin rate reached").toStdString();
  t.xLabel = tr("target spin rate (deg/s)").toStdString();
  t.radiusLabel = tr("radius of the dead-reckoned contact point (mm)").toStdString();
  // #d and #u are PLplot's escapes for a subscript.
  t.spinLabel = tr("spin rate reached |ω#dG#u| (deg/s)").toStdString();
  t.model = tr("model (planned)").toStdString();
  t.openLoop = tr("open loop: mean, min-max").toStdString();
  t.closedLoop = tr("closed loop: mean, min-max").toStdString();
  return t;
}

QString SweepPanel::caption(const std::string& benchPreset) const {
  if (benchPreset == "paper") return tr("simulated bench, preset paper: a calibrated model, not data");
  if (benchPreset.empty() || benchPreset == "ideal") {
    return tr("simulated bench, ideal (the planner's own model, not data)");
  }
  return tr("simulated bench, preset %1: a model, not data").arg(QString::fromStdString(benchPreset));
}

void SweepPanel::setRunning(bool running) {
  running_ = running;
  start_->setEnabled(!running);
  cancel_->setEnabled(running);
  for (QWidget* w : std::initializer_list<QWidget*>{targets_, repeats_, f_, cycles_, loops_,
                                                    bench_, folder_}) {
    w->setEnabled(!running);
  }
  setProgress(done_, total_);
}

void SweepPanel::setProgress(int done, int total) {
  done_ = done;
  total_ = total;
  progress_->setRange(0, std::max(1, total));
  progress_->setValue(std::clamp(done, 0, std::max(1, total)));
  if (total <= 0) {
    progress_->setFormat(QString());
  } else if (done >= total) {
    progress_->setFormat(tr("%1 runs done").arg(total));
  } else if (!running_) {  // stopped short: what it got to
    progress_->setFormat(tr("%1 of %2 runs").arg(done).arg(total));
  } else {
    progress_->setFormat(tr("run %1 of %2").arg(done + 1).arg(total));
  }
}

void SweepPanel::setStatus(const QString& text) { status_->setText(text); }
QString SweepPanel::status() const { return status_->text(); }

void SweepPanel::setFigures(const QImage& radius, const QImage& spin) {
  radius_ = radius;
  spin_ = spin;
  showFigures();
}

QImage SweepPanel::shownRadius() const {
  const QPixmap p = radiusPlot_->pixmap();
  return p.isNull() ? QImage() : p.toImage();
}

QImage SweepPanel::shownSpin() const {
  const QPixmap p = spinPlot_->pixmap();
  return p.isNull() ? QImage() : p.toImage();
}

void SweepPanel::showFigures() {
  const int width = std::max(kMinFigureWidthPx, contentsRect().width() - 2 * layout()->spacing());
  for (auto [label, image] : {std::pair{radiusPlot_, &radius_}, std::pair{spinPlot_, &spin_}}) {
    if (image->isNull()) {
      label->clear();
      continue;
    }
    label->setPixmap(QPixmap::fromImage(
        image->scaledToWidth(std::min(width, image->width()), Qt::SmoothTransformation)));
  }
}

void SweepPanel::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  showFigures();
}

void SweepPanel::retranslate() {
  targetsLabel_->setText(tr("Targets (deg/s)"));
  targets_->setToolTip(tr("Spin rates to run, separated by commas; the default is the paper's 12 "
                          "targets from 0.06 to 15 deg/s"));
  repeatsLabel_->setText(tr("Repeats"));
  fLabel_->setText(tr("f"));
  f_->setToolTip(tr("f of the contact point's circle. A target that needs more finger travel than "
                    "the hand has at this f runs at the lowest f that fits."));
  cyclesLabel_->setText(tr("Cycles per run"));
  loopsLabel_->setText(tr("Closed loop"));
  loops_->setItemText(0, tr("off"));
  loops_->setItemText(1, tr("on"));
  loops_->setItemText(2, tr("both (open and closed loop)"));
  benchLabel_->setText(tr("Simulated bench"));
  for (int i = 0; i < bench_->count(); ++i) {
    const QString name = bench_->itemData(i).toString();
    bench_->setItemText(i, name == QLatin1String("paper") ? tr("paper (a calibrated model)")
                                                          : tr("ideal (the planner's model)"));
  }
  folderLabel_->setText(tr("Output folder"));
  folder_->setToolTip(tr("Each sweep writes sweep.csv, the plots and its runs into a new folder "
                         "here"));
  openFolder_->setText(tr("Open folder"));
  note_->setText(tr("Runs ballcloth-cli sweep on the simulated bench, as fast as it computes; "
                    "every run is recorded. The figures of a simulated bench come from a model, "
                    "not from data."));
  start_->setText(tr("Start sweep"));
  cancel_->setText(tr("Cancel"));
  setProgress(done_, total_);
}

void SweepPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace ballcloth::widgets
