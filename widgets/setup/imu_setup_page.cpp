#include "widgets/setup/imu_setup_page.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "device/transport/open_transport.h"
#include "device/witmotion/frame.h"
#include "device/witmotion/imu_setup.h"

namespace ballcloth::widgets {
namespace {

struct StepOutcome {
  std::string openError;  // the port could not be opened or the IMU not found
  int baud = 0;
  device::wit::ImuListen listen;
  device::wit::ImuCommandResult command;
  device::wit::RestResult rest;
};

QString vectorText(const Eigen::Vector3d& v, int decimals) {
  return QStringLiteral("(%1, %2, %3)")
      .arg(v.x(), 0, 'f', decimals)
      .arg(v.y(), 0, 'f', decimals)
      .arg(v.z(), 0, 'f', decimals);
}

}  // namespace

ImuSetupPage::ImuSetupPage(BenchSetupContext& context, QWidget* parent)
    : QWizardPage(parent), context_(context) {
  setTitle(tr("IMU"));
  setSubTitle(
      tr("Find the IMU in the ball, set its output rate, and measure its gyro bias and "
         "mounting tilt with the ball at rest."));
  auto* layout = new QVBoxLayout(this);

  auto* linkBox = new QGroupBox(tr("Link"), this);
  auto* link = new QFormLayout(linkBox);
  detect_ = new QPushButton(tr("Find the IMU"), linkBox);
  info_ = new QLabel(tr("not checked yet"), linkBox);
  info_->setWordWrap(true);
  link->addRow(detect_, info_);
  auto* rateRow = new QHBoxLayout();
  rate_ = new QComboBox(linkBox);
  for (int hz : {10, 50, 100, 200}) rate_->addItem(tr("%1 Hz").arg(hz), hz);
  rate_->setCurrentIndex(rate_->findData(static_cast<int>(context_.imuRateHz)));
  setRate_ = new QPushButton(tr("Set and save the rate"), linkBox);
  rateRow->addWidget(rate_);
  rateRow->addWidget(setRate_);
  rateRow->addStretch(1);
  link->addRow(tr("Output rate"), rateRow);
  layout->addWidget(linkBox);

  auto* restBox = new QGroupBox(tr("At rest (leave the ball and the fingertips still)"), this);
  auto* rest = new QFormLayout(restBox);
  seconds_ = new QDoubleSpinBox(restBox);
  seconds_->setRange(0.5, 60.0);
  seconds_->setValue(5.0);
  seconds_->setSuffix(tr(" s"));
  rest->addRow(tr("Measure for"), seconds_);
  bias_ = new QPushButton(tr("Measure gyro bias"), restBox);
  biasResult_ = new QLabel(
      tr("bias %1 deg/s (not measured)").arg(vectorText(context_.gyroBiasDps, 3)), restBox);
  rest->addRow(bias_, biasResult_);
  level_ = new QPushButton(tr("Measure mounting tilt"), restBox);
  levelResult_ = new QLabel(tr("roll %1 deg, pitch %2 deg (not measured)")
                                .arg(context_.mountingOffsetDeg.x(), 0, 'f', 2)
                                .arg(context_.mountingOffsetDeg.y(), 0, 'f', 2),
                            restBox);
  rest->addRow(level_, levelResult_);
  layout->addWidget(restBox);

  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  layout->addStretch(1);

  connect(detect_, &QPushButton::clicked, this, [this] { start(Step::kDetect); });
  connect(setRate_, &QPushButton::clicked, this, [this] { start(Step::kSetRate); });
  connect(bias_, &QPushButton::clicked, this, [this] { start(Step::kBias); });
  connect(level_, &QPushButton::clicked, this, [this] { start(Step::kLevel); });
}

QString ImuSetupPage::infoText() const { return info_->text(); }
QString ImuSetupPage::biasText() const { return biasResult_->text(); }
QString ImuSetupPage::levelText() const { return levelResult_->text(); }
QString ImuSetupPage::statusText() const { return status_->text(); }

void ImuSetupPage::setBusy(bool busy) {
  busy_ = busy;
  for (QWidget* w : {static_cast<QWidget*>(detect_), static_cast<QWidget*>(setRate_),
                     static_cast<QWidget*>(bias_), static_cast<QWidget*>(level_)}) {
    w->setEnabled(!busy);
  }
}

void ImuSetupPage::setStatus(const QString& text, bool failure) {
  status_->setText(text);
  status_->setStyleSheet(failure ? QStringLiteral("color: #b00020;") : QString());
}

void ImuSetupPage::start(Step step) {
  if (busy_) return;
  if (context_.imuPort.empty()) {
    setStatus(tr("Choose the IMU's port first."), true);
    return;
  }
  setBusy(true);
  const double seconds = seconds_->value();
  switch (step) {
    case Step::kDetect:
      setStatus(tr("Looking for the IMU on %1…").arg(QString::fromStdString(context_.imuPort)),
                false);
      break;
    case Step::kSetRate:
      setStatus(tr("Setting the output rate…"), false);
      break;
    case Step::kBias:
    case Step::kLevel:
      setStatus(tr("Measuring for %1 s: keep the ball and the fingertips still…").arg(seconds),
                false);
      break;
  }
  const std::string port = context_.imuPort;
  const int baud = step == Step::kDetect ? 0 : context_.imuBaud;
  const int hz = rate_->currentData().toInt();
  tasks_.run(
      [port, baud, hz, seconds, step] {
        StepOutcome o;
        auto transport = device::makeTransport(port);
        o.openError = device::wit::openImu(*transport, baud, &o.baud);
        if (!o.openError.empty()) return o;
        const device::Clock& clock = *device::steadyClock();
        switch (step) {
          case Step::kDetect:
            o.listen = device::wit::listenImu(*transport, 1.0, clock);
            break;
          case Step::kSetRate:
            o.command = device::wit::setImuOutputRate(*transport, hz, clock);
            break;
          case Step::kBias:
          case Step::kLevel:
            o.rest = device::wit::measureRest(*transport, seconds, clock);
            break;
        }
        return o;
      },
      [this, step, hz](StepOutcome o) {
        setBusy(false);
        if (!o.openError.empty()) {
          setStatus(tr("The IMU was not found: %1").arg(QString::fromStdString(o.openError)), true);
          emit stepFinished();
          return;
        }
        context_.imuBaud = o.baud;
        switch (step) {
          case Step::kDetect: {
            namespace ft = device::wit::frame_type;
            const auto count = [&](std::uint8_t t) {
              const auto it = o.listen.frames.find(t);
              return it == o.listen.frames.end() ? 0ULL
                                                 : static_cast<unsigned long long>(it->second);
            };
            info_->setText(tr("%1 baud, %2 Hz (setting %3 Hz); in 1 s: %4 acceleration, %5 angular "
                              "velocity, %6 angle frames, %7 checksum errors")
                               .arg(o.baud)
                               .arg(o.listen.rateHz, 0, 'f', 1)
                               .arg(o.listen.nearestRateHz)
                               .arg(count(ft::kAcceleration))
                               .arg(count(ft::kAngularVelocity))
                               .arg(count(ft::kAngle))
                               .arg(o.listen.parser.checksumErrors));
            if (o.listen.nearestRateHz == 0) {
              setStatus(tr("The IMU answers at %1 baud but sent no gyro frames.").arg(o.baud),
                        true);
            } else {
              context_.imuRateHz = o.listen.nearestRateHz;
              rate_->setCurrentIndex(rate_->findData(o.listen.nearestRateHz));
              setStatus(tr("IMU found."), false);
            }
            break;
          }
          case Step::kSetRate:
            if (!o.command.ok()) {
              setStatus(tr("The IMU did not take the rate of %1 Hz: it sends at %2 Hz. Try again.")
                            .arg(hz)
                            .arg(o.command.listen.rateHz, 0, 'f', 1),
                        true);
            } else {
              context_.imuRateHz = hz;
              setStatus(tr("Output rate set to %1 Hz and saved.").arg(hz), false);
            }
            break;
          case Step::kBias:
          case Step::kLevel: {
            using device::wit::RestProblem;
            const device::wit::RestResult& r = o.rest;
            if (r.problem == RestProblem::kMoved) {
              setStatus(tr("Refused: the ball moved during the measurement. Leave it and the "
                           "fingertips still and measure again."),
                        true);
            } else if (r.problem == RestProblem::kStopped) {
              setStatus(tr("Refused: the IMU stopped sending for %1 s during the measurement. "
                           "Check its power and link, then measure again.")
                            .arg(r.problemValue, 0, 'f', 2),
                        true);
            } else if (r.problem == RestProblem::kTooFew) {
              setStatus(
                  tr("Refused: only %1 readings came. Measure for longer.").arg(r.problemValue),
                  true);
            } else if (step == Step::kBias) {
              context_.gyroBiasDps = r.biasDps;
              biasResult_->setText(tr("bias %1 deg/s, spread %2 deg/s, %3 samples")
                                       .arg(vectorText(r.biasDps, 3))
                                       .arg(vectorText(r.stdDps, 3))
                                       .arg(r.samples));
              setStatus(tr("Gyro bias measured."), false);
            } else {
              context_.mountingOffsetDeg = {r.tilt.rollDeg, r.tilt.pitchDeg, 0.0};
              levelResult_->setText(tr("roll %1 deg, pitch %2 deg, %3 samples")
                                        .arg(r.tilt.rollDeg, 0, 'f', 2)
                                        .arg(r.tilt.pitchDeg, 0, 'f', 2)
                                        .arg(r.samples));
              setStatus(tr("Mounting tilt measured."), false);
            }
            break;
          }
        }
        emit stepFinished();
      });
}

}  // namespace ballcloth::widgets
