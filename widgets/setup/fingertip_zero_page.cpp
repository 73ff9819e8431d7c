#include "widgets/setup/fingertip_zero_page.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QStringList>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "device/dynamixel/fingertip_zeroing.h"
#include "widgets/common/device_text.h"
#include "widgets/setup/servo_session.h"

namespace ballcloth::widgets {
namespace {

constexpr std::array<double, 4> kSteps{-1.0, -0.1, 0.1, 1.0};
constexpr double kDirectionMm = 2.0;

}  // namespace

FingertipZeroPage::FingertipZeroPage(BenchSetupContext& context, QWidget* parent)
    : QWizardPage(parent), context_(context), session_(std::make_shared<ServoSession>()) {
  setTitle(tr("Fingertip zero and direction"));
  setSubTitle(
      tr("With torque on, jog each fingertip until the cloth is level, then set the zero. "
         "Then check that each fingertip rises when asked to. Leaving this page turns the torque "
         "off and frees the servo bus."));
  auto* layout = new QVBoxLayout(this);

  auto* jogBox = new QGroupBox(tr("Level the cloth"), this);
  auto* grid = new QGridLayout(jogBox);
  for (int f = 0; f < 2; ++f) {
    grid->addWidget(new QLabel(tr("Finger %1").arg(f + 1), jogBox), f, 0);
    for (std::size_t k = 0; k < kSteps.size(); ++k) {
      const double mm = kSteps[k];
      auto* b = new QPushButton(mm > 0 ? tr("+%1 mm").arg(mm) : tr("%1 mm").arg(mm), jogBox);
      b->setAutoRepeat(true);
      b->setAutoRepeatDelay(400);
      b->setAutoRepeatInterval(100);
      connect(b, &QPushButton::clicked, this, [this, f, mm] { jog(f, mm); });
      jogButtons_[f][k] = b;
      grid->addWidget(b, f, 1 + static_cast<int>(k));
    }
    fingerLabels_[f] = new QLabel(tr("not read yet"), jogBox);
    fingerLabels_[f]->setMinimumWidth(220);
    grid->addWidget(fingerLabels_[f], f, 5);
  }
  grid->addWidget(
      new QLabel(tr("Keys: Up/Down move finger 1, Page Up/Page Down finger 2 by 0.1 mm; "
                    "with Shift by 1 mm."),
                 jogBox),
      2, 0, 1, 6);
  zeroButton_ = new QPushButton(tr("Set zero here"), jogBox);
  connect(zeroButton_, &QPushButton::clicked, this, &FingertipZeroPage::setZero);
  grid->addWidget(zeroButton_, 3, 0, 1, 2);
  layout->addWidget(jogBox);

  auto* dirBox = new QGroupBox(tr("Direction"), this);
  auto* dir = new QGridLayout(dirBox);
  checkButton_ = new QPushButton(tr("Check direction (each fingertip up 2 mm and back)"), dirBox);
  connect(checkButton_, &QPushButton::clicked, this, &FingertipZeroPage::checkDirection);
  dir->addWidget(checkButton_, 0, 0, 1, 3);
  for (int f = 0; f < 2; ++f) {
    dir->addWidget(new QLabel(tr("Did finger %1 rise?").arg(f + 1), dirBox), f + 1, 0);
    for (int r = 0; r < 2; ++r) {
      const bool rose = r == 0;
      auto* b = new QPushButton(rose ? tr("It rose") : tr("It went down"), dirBox);
      b->setEnabled(false);
      connect(b, &QPushButton::clicked, this, [this, f, rose] { answer(f, rose); });
      answerButtons_[f][r] = b;
      dir->addWidget(b, f + 1, 1 + r);
    }
  }
  layout->addWidget(dirBox);

  auto* form = new QFormLayout();
  pinionRadius_ = new QDoubleSpinBox(this);
  pinionRadius_->setRange(1.0, 50.0);
  pinionRadius_->setDecimals(3);
  pinionRadius_->setSuffix(tr(" mm"));
  pinionRadius_->setValue(
      device::dxl::pinionRadiusForMmPerTick(context_.calibration.fingers[0].mmPerTick));
  connect(pinionRadius_, &QDoubleSpinBox::valueChanged, this, [this](double r) {
    for (auto& f : context_.calibration.fingers)
      f.mmPerTick = device::dxl::mmPerTickForPinionRadius(r);
  });
  form->addRow(tr("Pinion pitch radius"), pinionRadius_);
  layout->addLayout(form);

  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  layout->addStretch(1);
  setFocusPolicy(Qt::StrongFocus);
}

FingertipZeroPage::~FingertipZeroPage() = default;

QString FingertipZeroPage::fingerText(int finger) const { return fingerLabels_[finger]->text(); }
QString FingertipZeroPage::statusText() const { return status_->text(); }

QPushButton* FingertipZeroPage::jogButton(int finger, double mm) const {
  for (std::size_t k = 0; k < kSteps.size(); ++k) {
    if (std::abs(kSteps[k] - mm) < 1e-9) return jogButtons_[finger][k];
  }
  return nullptr;
}

QPushButton* FingertipZeroPage::answerButton(int finger, bool rose) const {
  return answerButtons_[finger][rose ? 0 : 1];
}

void FingertipZeroPage::keyPressEvent(QKeyEvent* event) {
  const double step = (event->modifiers() & Qt::ShiftModifier) ? 1.0 : 0.1;
  switch (event->key()) {
    case Qt::Key_Up:
      return jog(0, step);
    case Qt::Key_Down:
      return jog(0, -step);
    case Qt::Key_PageUp:
      return jog(1, step);
    case Qt::Key_PageDown:
      return jog(1, -step);
    default:
      QWizardPage::keyPressEvent(event);
  }
}

void FingertipZeroPage::setStatus(const QString& text, bool failure) {
  status_->setText(text);
  status_->setStyleSheet(failure ? QStringLiteral("color: #b00020;") : QString());
}

void FingertipZeroPage::showFinger(int finger, int ticks) {
  const auto& f = context_.calibration.fingers[static_cast<std::size_t>(finger)];
  fingerLabels_[finger]->setText(
      tr("%1 ticks (%2 mm from zero)").arg(ticks).arg(f.toMm(ticks), 0, 'f', 2));
}

void FingertipZeroPage::jog(int finger, double mm) {
  pendingMm_[static_cast<std::size_t>(finger)] += mm;
  pump();
}

// Runs step(FingertipZeroing&) on the bus in the background with the page busy, then
// shown(error, result) on the UI thread (error: the step's own failure as failure(result) gives
// it), then the next pending jog. A bus that cannot be opened is said here, for every step alike.
template <class Step, class Failure, class Shown>
void FingertipZeroPage::runStep(Step step, Failure failure, Shown shown) {
  if (context_.servoPort.empty()) {
    showPortFailure({});
    return;
  }
  busy_ = true;
  using Result = decltype(step(std::declval<device::dxl::FingertipZeroing&>()));
  struct Outcome {
    device::TransportStatus port;  // the bus could not be opened
    std::string error;
    Result result;
    bool open = false;
  };
  tasks_.run(
      [session = session_, port = context_.servoPort, baud = context_.servoBaud,
       calibration = context_.calibration, step, failure] {
        Outcome o;
        o.result = session->with(port, baud, calibration, &o.port, step);
        if (o.port.ok()) o.error = failure(o.result);
        o.open = session->isOpen();
        return o;
      },
      [this, shown](Outcome o) {
        busy_ = false;
        portOpen_ = o.open;
        if (!o.port.ok()) {
          showPortFailure(o.port);
        } else {
          shown(QString::fromStdString(o.error), o.result);
        }
        emit stepFinished();
        if (releaseWanted_) {
          releasePort();
        } else {
          pump();
        }
      });
}

// Outside the template, where lupdate files the texts under this class.
void FingertipZeroPage::showPortFailure(const device::TransportStatus& failure) {
  pendingMm_ = {0.0, 0.0};
  if (context_.servoPort.empty()) {
    setStatus(tr("No servo bus port chosen: pick it on the Ports page."), true);
    return;
  }
  setStatus(tr("The servo bus could not be opened: %1")
                .arg(DeviceText::transportError(failure.error,
                                                QString::fromStdString(context_.servoPort))),
            true);
}

void FingertipZeroPage::releasePort() {
  pendingMm_ = {0.0, 0.0};
  if (busy_) {
    releaseWanted_ = true;  // once the step has ended
    return;
  }
  releaseWanted_ = false;
  if (releasing_) return;
  if (!portOpen_) {
    emit portReleased();
    return;
  }
  releasing_ = true;
  tasks_.run(
      [session = session_] {
        session->close();
        return true;
      },
      [this, port = QString::fromStdString(context_.servoPort)](bool) {
        releasing_ = false;
        portOpen_ = false;
        for (auto& row : answerButtons_) {
          for (QPushButton* b : row) b->setEnabled(false);
        }
        setStatus(tr("Torque off; %1 is free for the hand.").arg(port), false);
        emit portReleased();
      });
}

// Sends the distance added up for one finger, if no step is running.
void FingertipZeroPage::pump() {
  if (busy_ || releasing_) return;
  int finger = -1;
  for (int f = 0; f < 2; ++f) {
    if (std::abs(pendingMm_[static_cast<std::size_t>(f)]) > 1e-9) finger = f;
  }
  if (finger < 0) return;
  const double mm = std::clamp(pendingMm_[static_cast<std::size_t>(finger)], -10.0, 10.0);
  pendingMm_[static_cast<std::size_t>(finger)] = 0.0;
  runStep([finger, mm](device::dxl::FingertipZeroing& z) { return z.jog(finger, mm); },
          [](const device::dxl::FingerMove& m) { return m.error; },
          [this, finger](const QString& error, const device::dxl::FingerMove& m) {
            if (!error.isEmpty()) {
              pendingMm_ = {0.0, 0.0};
              setStatus(tr("Finger %1 did not move: %2").arg(finger + 1).arg(error), true);
              return;
            }
            showFinger(finger, m.presentTicks);
            setStatus(tr("Finger %1 moved to %2 ticks.").arg(finger + 1).arg(m.presentTicks), false);
          });
}

void FingertipZeroPage::setZero() {
  if (busy_ || releasing_) return;
  using Present = device::dxl::BusResult<std::array<std::int32_t, 2>>;
  runStep([](device::dxl::FingertipZeroing& z) { return z.presentTicks(); },
          [](const Present& p) { return p.ok() ? std::string() : p.status.message; },
          [this](const QString& error, const Present& p) {
            if (!error.isEmpty()) {
              setStatus(tr("The zero was not set: %1").arg(error), true);
              return;
            }
            context_.calibration = device::dxl::withZero(context_.calibration, p.value);
            for (int f = 0; f < 2; ++f) showFinger(f, p.value[static_cast<std::size_t>(f)]);
            setStatus(tr("Zero set: finger 1 at %1 ticks, finger 2 at %2 ticks.")
                          .arg(p.value[0])
                          .arg(p.value[1]),
                      false);
          });
}

void FingertipZeroPage::checkDirection() {
  if (busy_ || releasing_) return;
  setStatus(tr("Watch the fingertips: each moves up 2 mm and back."), false);
  using Moves = std::array<device::dxl::FingerMove, 2>;
  runStep(
      [](device::dxl::FingertipZeroing& z) {
        Moves m;
        for (int f = 0; f < 2; ++f) {
          m[f] = z.checkDirection(f, kDirectionMm);
          if (!m[f].ok()) break;
        }
        return m;
      },
      [](const Moves&) { return std::string(); },
      [this](const QString&, const Moves& m) {
        QStringList lines;
        bool failed = false;
        for (int f = 0; f < 2; ++f) {
          if (!m[f].ok()) {
            lines << tr("Finger %1 could not be checked: %2")
                         .arg(f + 1)
                         .arg(QString::fromStdString(m[f].error));
            failed = true;
            break;
          }
          lines << tr("Finger %1 moved %2 ticks up and back.").arg(f + 1).arg(m[f].movedTicks());
          for (QPushButton* b : answerButtons_[f]) b->setEnabled(true);
        }
        if (!failed) lines << tr("Say for each finger whether it rose.");
        setStatus(lines.join(QLatin1Char('\n')), failed);
      });
}

void FingertipZeroPage::answer(int finger, bool rose) {
  context_.calibration = device::dxl::withConfirmedDirection(context_.calibration, finger, rose);
  for (QPushButton* b : answerButtons_[finger]) b->setEnabled(false);
  setStatus(tr("Finger %1: sign %2.")
                .arg(finger + 1)
                .arg(context_.calibration.fingers[static_cast<std::size_t>(finger)].sign),
            false);
}

}  // namespace ballcloth::widgets
