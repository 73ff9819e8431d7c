#include "app/gui/sweep_service.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "device/run/run_controller.h"
#include "device/run/sweep_failure.h"
#include "model/linear_map.h"
#include "model/number_text.h"
#include "widgets/common/device_text.h"
#include "widgets/panels/sweep_panel.h"

namespace ballcloth::gui {
namespace {

// The figures as drawn for the panel, scaled down to its width there.
constexpr int kPanelFigureWidthPx = 720;
constexpr int kPanelFigureHeightPx = 460;
// How long closing the GUI waits for a cancelled sweep to write its finished rows.
constexpr int kStopWaitMs = 5000;
constexpr int kErrTailBytes = 4096;

QString arg(double v) { return QString::fromStdString(model::roundTripText(v)); }

QImage drawForPanel(const device::SweepPlotInput& input, device::SweepFigure figure) {
  const QTemporaryDir temp;
  if (!temp.isValid()) return {};
  const QString file = temp.filePath(QStringLiteral("figure.png"));
  if (!device::drawSweepFigure(input, figure, device::PlotFormat::kPng, file.toStdString(),
                               kPanelFigureWidthPx, kPanelFigureHeightPx)
           .empty()) {
    return {};
  }
  return QImage(file);
}

QString lastLine(const QByteArray& text) {
  const QStringList lines = QString::fromUtf8(text).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
  return lines.isEmpty() ? QString() : lines.back().trimmed();
}

// The sweep's table and figures for the panel, read and drawn off the UI thread.
struct Drawn {
  std::vector<device::SweepRow> rows;
  QString error;
  QImage radius;
  QImage spin;
};

Drawn readAndDraw(const SweepLaunch& launch) {
  Drawn d;
  const device::SweepCsv csv =
      device::readSweepCsv(std::filesystem::path(launch.dir.toStdString()) / "sweep.csv");
  if (!csv.ok) {
    d.error = QString::fromStdString(csv.error);
    return d;
  }
  d.rows = csv.rows;
  if (d.rows.empty()) return d;
  const model::LinearFit fit = model::fitLinearMap(launch.params);
  if (!fit.ok) {
    d.error = QString::fromStdString("fitting the linear map failed: " + fit.error);
    return d;
  }
  device::SweepPlotInput input = device::sweepPlotInput(
      d.rows, launch.request.fHz, fit.map, launch.params, device::RunOptions{}.zLimitMm);
  input.text = launch.text;
  input.caption = launch.caption.toStdString();
  d.radius = drawForPanel(input, device::SweepFigure::kRadius);
  d.spin = drawForPanel(input, device::SweepFigure::kSpin);
  return d;
}

int plannedRuns(const device::SweepRequest& r) {
  const int loops = r.loops == device::SweepLoops::kBoth ? 2 : 1;
  return static_cast<int>(r.targetsDegPerS.size()) * r.repeats * loops;
}

}  // namespace

SweepService::SweepService(QString cli, QObject* parent)
    : QObject(parent), cli_(cli.isEmpty() ? defaultCliPath() : std::move(cli)) {}

SweepService::~SweepService() {
  if (process_) {
    process_->disconnect(this);
    process_->terminate();  // the CLI keeps the finished runs' rows
    if (!process_->waitForFinished(kStopWaitMs)) process_->kill();
    process_->waitForFinished(kStopWaitMs);
  }
}

QString SweepService::defaultCliPath() {
  const QDir here(QCoreApplication::applicationDirPath());
  const QString installed = here.filePath(QStringLiteral("ballcloth-cli"));
  if (QFileInfo(installed).isExecutable()) return installed;
  return QDir::cleanPath(here.filePath(QStringLiteral("../cli/ballcloth-cli")));
}

QStringList SweepService::arguments(const SweepLaunch& l) {
  QStringList targets;
  for (double w : l.request.targetsDegPerS) targets << arg(w);
  const char* loops = l.request.loops == device::SweepLoops::kBoth     ? "both"
                      : l.request.loops == device::SweepLoops::kClosed ? "on"
                                                                        : "off";
  QStringList a = {QStringLiteral("sweep"),
                   QStringLiteral("--simulated"),
                   QStringLiteral("--spin-deg-s"),
                   targets.join(QLatin1Char(',')),
                   QStringLiteral("--repeats"),
                   QString::number(l.request.repeats),
                   QStringLiteral("--f"),
                   arg(l.request.fHz),
                   QStringLiteral("--cycles"),
                   QString::number(l.request.cycles),
                   QStringLiteral("--closed-loop=") + QLatin1String(loops),
                   QStringLiteral("--bench-preset"),
                   QString::fromStdString(l.benchPreset),
                   QStringLiteral("--time-scale"),
                   arg(l.timeScale),
                   QStringLiteral("--a"),
                   arg(l.params.a),
                   QStringLiteral("--A"),
                   arg(l.params.A),
                   QStringLiteral("--R"),
                   arg(l.params.R),
                   QStringLiteral("--out"),
                   l.dir,
                   QStringLiteral("--json")};
  if (l.parallel > 0) a << QStringLiteral("--parallel") << QString::number(l.parallel);
  return a;
}

QString SweepService::start(const SweepLaunch& launch) {
  if (running()) return {};
  if (!QFileInfo(cli_).isExecutable()) {
    return tr("The sweep needs ballcloth-cli, which is not at %1.").arg(cli_);
  }
  if (!QDir().mkpath(launch.dir) || !QFileInfo(launch.dir).isWritable()) {
    return tr("Output folder: cannot write into %1.").arg(launch.dir);
  }
  launch_ = launch;
  done_ = 0;
  total_ = plannedRuns(launch.request);
  cancelled_ = false;
  errBuffer_.clear();
  errTail_.clear();
  process_ = std::make_unique<QProcess>();
  process_->setProgram(cli_);
  process_->setArguments(arguments(launch));
  connect(process_.get(), &QProcess::readyReadStandardError, this, &SweepService::readProgress);
  connect(process_.get(), &QProcess::finished, this, &SweepService::processEnded);
  connect(process_.get(), &QProcess::errorOccurred, this, [this](QProcess::ProcessError e) {
    if (e == QProcess::FailedToStart) processEnded(-1, QProcess::CrashExit);
  });
  emit progress(done_, total_);
  process_->start();
  return {};
}

void SweepService::cancel() {
  if (!process_) return;
  cancelled_ = true;
  process_->terminate();
}

void SweepService::readProgress() {
  if (!process_) return;
  const QByteArray chunk = process_->readAllStandardError();
  errBuffer_ += chunk;
  errTail_ = (errTail_ + chunk).right(kErrTailBytes);
  static const QRegularExpression runLine(QStringLiteral("^run (\\d+) of (\\d+): "));
  qsizetype nl = 0;
  while ((nl = errBuffer_.indexOf('\n')) >= 0) {
    const QString line = QString::fromUtf8(errBuffer_.left(nl));
    errBuffer_.remove(0, nl + 1);
    const QRegularExpressionMatch m = runLine.match(line);
    if (!m.hasMatch()) continue;
    done_ = m.captured(1).toInt();
    total_ = m.captured(2).toInt();
    emit progress(done_, total_);
  }
}

void SweepService::processEnded(int exitCode, QProcess::ExitStatus status) {
  if (!process_) return;
  readProgress();
  std::unique_ptr<QProcess> ended = std::move(process_);
  ended->disconnect(this);
  SweepOutcome outcome;
  outcome.runsPlanned = total_;
  outcome.dir = launch_.dir;
  constexpr int kExitStopped = 130;  // ballcloth-cli's exit status when a signal stopped it
  if (status == QProcess::CrashExit && exitCode == -1 && ended->error() == QProcess::FailedToStart) {
    outcome.error = tr("ballcloth-cli did not start: %1").arg(ended->errorString());
  } else if (status == QProcess::NormalExit && exitCode == kExitStopped) {
    outcome.cancelled = true;
  } else if (status != QProcess::NormalExit || exitCode != 0) {
    // A failed run comes as data (device/run/sweep_failure.h), worded here in the UI's language;
    // only what the CLI reports as text alone (a refused command line) stays its English.
    const nlohmann::json out =
        nlohmann::json::parse(ended->readAllStandardOutput().toStdString(), nullptr, false);
    QString message;
    if (const auto failure = out.is_object() && out.contains("failure")
                                 ? device::sweepFailureFromJson(out.at("failure"))
                                 : std::nullopt) {
      message = widgets::DeviceText::sweepFailure(*failure);
    } else if (out.is_object() && out.contains("error") && out.at("error").is_string()) {
      message = QString::fromStdString(out.at("error").get<std::string>());
    } else {
      message = lastLine(errTail_);
    }
    outcome.error = message.isEmpty() ? tr("ballcloth-cli ended with status %1").arg(exitCode)
                                      : message;
    outcome.cancelled = cancelled_;
  }
  ended->deleteLater();
  ended.release();
  drawing_ = true;
  tasks_.run([launch = launch_] { return readAndDraw(launch); },
             [this, outcome](Drawn drawn) mutable {
               drawing_ = false;
               outcome.rows = std::move(drawn.rows);
               outcome.radius = std::move(drawn.radius);
               outcome.spin = std::move(drawn.spin);
               if (outcome.error.isEmpty()) outcome.error = drawn.error;
               emit progress(static_cast<int>(outcome.rows.size()), outcome.runsPlanned);
               emit finished(outcome);
             });
}

void connectSweepService(SweepService& service, widgets::SweepPanel& panel,
                         std::function<SweepLaunch(const widgets::SweepStart&)> launchFor) {
  QObject::connect(
      &panel, &widgets::SweepPanel::startRequested, &service,
      [&service, &panel, launchFor = std::move(launchFor)](const widgets::SweepStart& start) {
        if (service.running()) return;
        SweepLaunch launch = launchFor(start);
        launch.request = start.request;
        launch.benchPreset = start.benchPreset;
        launch.text = panel.plotText();
        launch.caption = panel.caption(start.benchPreset);
        const QString error = service.start(launch);
        if (!error.isEmpty()) {
          panel.setStatus(error);
          return;
        }
        panel.setLastSweepFolder(launch.dir);
        panel.setRunning(true);
        panel.setStatus(widgets::SweepPanel::tr("Recording into %1").arg(launch.dir));
      });
  QObject::connect(&panel, &widgets::SweepPanel::cancelRequested, &service, &SweepService::cancel);
  QObject::connect(&service, &SweepService::progress, &panel, &widgets::SweepPanel::setProgress);
  QObject::connect(&service, &SweepService::finished, &panel, [&panel](const SweepOutcome& o) {
    panel.setRunning(false);
    const int kept = static_cast<int>(o.rows.size());
    if (!o.error.isEmpty()) {
      panel.setStatus(widgets::SweepPanel::tr("The sweep stopped: %1 (%2 of %3 runs kept in %4)")
                          .arg(o.error)
                          .arg(kept)
                          .arg(o.runsPlanned)
                          .arg(o.dir));
    } else if (o.cancelled) {
      panel.setStatus(widgets::SweepPanel::tr("Cancelled: %1 of %2 runs kept in %3")
                          .arg(kept)
                          .arg(o.runsPlanned)
                          .arg(o.dir));
    } else {
      panel.setStatus(widgets::SweepPanel::tr("%1 runs in %2").arg(kept).arg(o.dir));
    }
    if (kept > 0) panel.setFigures(o.radius, o.spin);
  });
}

}  // namespace ballcloth::gui
