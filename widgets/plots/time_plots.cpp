#include "widgets/plots/time_plots.h"

#include <QVBoxLayout>
#include <vector>

#include "widgets/plots/csv_table.h"
#include "widgets/plots/time_plot.h"

namespace ballcloth::widgets {

namespace {
const QColor kReference(30, 150, 60);
const QColor kMeasured(200, 50, 170);
const QColor kThird(40, 110, 220);
}  // namespace

TimePlots::TimePlots(QWidget* parent)
    : QWidget(parent),
      xc_(new TimePlot(tr("Xc"), tr("mm"),
                       {{tr("reference"), kReference, Qt::DashLine}, {tr("measured"), kMeasured}},
                       this)),
      yc_(new TimePlot(tr("Yc"), tr("mm"),
                       {{tr("reference"), kReference, Qt::DashLine}, {tr("measured"), kMeasured}},
                       this)),
      spin_(new TimePlot(tr("Spin rate"), tr("deg/s"),
                         {{tr("target"), kReference, Qt::DashLine}, {tr("measured"), kMeasured}},
                         this)),
      euler_(new TimePlot(tr("Ball orientation"), tr("deg"),
                          {{tr("roll"), kMeasured, Qt::SolidLine, 360.0},
                           {tr("pitch"), kReference, Qt::SolidLine, 360.0},
                           {tr("yaw"), kThird, Qt::SolidLine, 360.0}},
                          this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  // One time axis, labelled once under the bottom plot: the upper plots keep only its grid.
  for (TimePlot* p : {xc_, yc_, spin_}) p->setTimeAxisLabelsShown(false);
  for (TimePlot* p : {xc_, yc_, spin_, euler_}) {
    layout->addWidget(p);
    // One time axis for all: zoom, pause and pan in any plot apply to every plot.
    for (TimePlot* q : {xc_, yc_, spin_, euler_}) {
      if (p == q) continue;
      connect(p, &TimePlot::windowSecondsChanged, q, &TimePlot::setWindowSeconds);
      connect(p, &TimePlot::pausedChanged, q, &TimePlot::setPaused);
      connect(p, &TimePlot::viewEndChanged, q, &TimePlot::setViewEnd);
    }
  }
  connect(xc_, &TimePlot::pausedChanged, this, &TimePlots::pausedChanged);
}

void TimePlots::appendSamples(std::span<const PlotSample> samples) {
  std::vector<double> t, xc, yc, spin, euler;
  t.reserve(samples.size());
  for (const PlotSample& s : samples) {
    t.push_back(s.tS);
    xc.insert(xc.end(), {s.XcrMm.x(), s.XceMm.x()});
    yc.insert(yc.end(), {s.XcrMm.y(), s.XceMm.y()});
    spin.insert(spin.end(), {s.spinTargetDegPerS, s.spinDegPerS});
    euler.insert(euler.end(), {s.eulerDeg.x(), s.eulerDeg.y(), s.eulerDeg.z()});
  }
  xc_->appendSamples(t, xc);
  yc_->appendSamples(t, yc);
  spin_->appendSamples(t, spin);
  euler_->appendSamples(t, euler);
}

void TimePlots::clear() {
  for (TimePlot* p : {xc_, yc_, spin_, euler_}) p->clear();
}

bool TimePlots::isPaused() const { return xc_->isPaused(); }

void TimePlots::setPaused(bool paused) { xc_->setPaused(paused); }

void TimePlots::setWindowSeconds(double s) { xc_->setWindowSeconds(s); }

QString TimePlots::exportCsv(const QString& path) const {
  // The four plots hold the same sample times (appendSamples feeds them together), so their
  // visible rows line up and are joined column-wise.
  QStringList header{QStringLiteral("t_s")};
  const struct {
    const TimePlot* plot;
    QString prefix;
  } parts[] = {{xc_, QStringLiteral("Xc")},
               {yc_, QStringLiteral("Yc")},
               {spin_, QStringLiteral("spin_deg_s")},
               {euler_, QStringLiteral("euler_deg")}};
  std::vector<std::vector<double>> rows = xc_->visibleRows();
  for (auto& r : rows) r.resize(1);
  for (const auto& part : parts) {
    for (int c = 0; c < part.plot->channelCount(); ++c) {
      header << part.prefix + ' ' + part.plot->channel(c).name;
    }
    const auto partRows = part.plot->visibleRows();
    if (partRows.size() != rows.size()) {
      return tr("plots disagree on the visible samples (%1 vs %2 rows)")
          .arg(partRows.size())
          .arg(rows.size());
    }
    for (std::size_t i = 0; i < rows.size(); ++i) {
      rows[i].insert(rows[i].end(), partRows[i].begin() + 1, partRows[i].end());
    }
  }
  return writeCsv(path, header, rows);
}

}  // namespace ballcloth::widgets
