#include "widgets/setup/save_profile_page.h"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStringList>
#include <QVBoxLayout>
#include <filesystem>

#include "device/dynamixel/fingertip_zeroing.h"
#include "widgets/setup/setup_profile.h"

namespace ballcloth::widgets {
namespace {

struct SaveOutcome {
  std::string readError;  // the file there is damaged (nothing written)
  std::string writeError;
};

QString orNone(const std::string& s, const QString& none) {
  return s.empty() ? none : QString::fromStdString(s);
}

}  // namespace

SaveProfilePage::SaveProfilePage(BenchSetupContext& context, const QString& path, QWidget* parent)
    : QWizardPage(parent), context_(context) {
  setTitle(tr("Save profile"));
  setSubTitle(tr("Keep everything this bench needs in one profile file."));
  auto* layout = new QVBoxLayout(this);
  auto* row = new QHBoxLayout();
  path_ = new QLineEdit(path, this);
  browse_ = new QPushButton(tr("Browse…"), this);
  save_ = new QPushButton(tr("Save"), this);
  row->addWidget(new QLabel(tr("Profile file"), this));
  row->addWidget(path_, 1);
  row->addWidget(browse_);
  row->addWidget(save_);
  layout->addLayout(row);
  summary_ = new QLabel(this);
  summary_->setTextFormat(Qt::PlainText);
  summary_->setWordWrap(true);
  layout->addWidget(summary_);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  layout->addStretch(1);
  connect(browse_, &QPushButton::clicked, this, [this] {
    const QString chosen = QFileDialog::getSaveFileName(
        this, tr("Save bench profile"), path_->text(), tr("Bench profiles (*.json)"));
    if (!chosen.isEmpty()) path_->setText(chosen);
  });
  connect(save_, &QPushButton::clicked, this, &SaveProfilePage::save);
  connect(path_, &QLineEdit::textChanged, this, [this] {
    saved_ = false;
    emit completeChanged();
  });
  refreshSummary();
}

void SaveProfilePage::initializePage() { refreshSummary(); }

QString SaveProfilePage::summaryText() const { return summary_->text(); }
QString SaveProfilePage::statusText() const { return status_->text(); }

void SaveProfilePage::setStatus(const QString& text, bool failure) {
  status_->setText(text);
  status_->setStyleSheet(failure ? QStringLiteral("color: #b00020;") : QString());
}

void SaveProfilePage::refreshSummary() {
  const BenchSetupContext& c = context_;
  const QString none = tr("not set");
  QStringList lines;
  lines << tr("Servo bus: %1 (USB serial %2), %3 baud")
               .arg(orNone(c.servoPort, none), orNone(c.servoPortSerial, none))
               .arg(c.servoBaud);
  lines << tr("IMU: %1 (USB serial %2), %3, %4 Hz")
               .arg(orNone(c.imuPort, none), orNone(c.imuPortSerial, none),
                    c.imuBaud == 0 ? tr("baud detected at start") : tr("%1 baud").arg(c.imuBaud))
               .arg(c.imuRateHz);
  for (int f = 0; f < 2; ++f) {
    const auto& fc = c.calibration.fingers[static_cast<std::size_t>(f)];
    lines << tr("Finger %1: servo %2, zero %3 ticks, sign %4, %5 mm per tick (pinion radius %6 mm)")
                 .arg(f + 1)
                 .arg(static_cast<int>(fc.servoId))
                 .arg(fc.zeroTicks)
                 .arg(fc.sign)
                 .arg(fc.mmPerTick, 0, 'f', 6)
                 .arg(device::dxl::pinionRadiusForMmPerTick(fc.mmPerTick), 0, 'f', 3);
  }
  lines << tr("Gyro bias: (%1, %2, %3) deg/s")
               .arg(c.gyroBiasDps.x(), 0, 'f', 3)
               .arg(c.gyroBiasDps.y(), 0, 'f', 3)
               .arg(c.gyroBiasDps.z(), 0, 'f', 3);
  lines << tr("Mounting tilt: roll %1 deg, pitch %2 deg")
               .arg(c.mountingOffsetDeg.x(), 0, 'f', 2)
               .arg(c.mountingOffsetDeg.y(), 0, 'f', 2);
  summary_->setText(lines.join(QLatin1Char('\n')));
}

void SaveProfilePage::save() {
  if (busy_) return;
  const QString path = path_->text().trimmed();
  if (path.isEmpty()) {
    setStatus(tr("Choose a file for the profile."), true);
    return;
  }
  busy_ = true;
  save_->setEnabled(false);
  refreshSummary();
  const BenchSetupContext context = context_;
  const std::string file = path.toStdString();
  const bool replaceDamaged = overwriteConfirmed_ == path;
  tasks_.run(
      [context, file, replaceDamaged] {
        SaveOutcome o;
        device::BenchProfile base;
        if (std::filesystem::exists(file)) {
          const device::ProfileLoad old = device::loadBenchProfile(file);
          if (old.profile) {
            base = *old.profile;
          } else if (!replaceDamaged) {
            o.readError = old.error;
            return o;
          }
        }
        o.writeError = device::saveBenchProfile(file, profileFromContext(context, base));
        return o;
      },
      [this, path](SaveOutcome o) {
        busy_ = false;
        save_->setEnabled(true);
        if (!o.readError.empty()) {
          overwriteConfirmed_ = path;
          setStatus(tr("Not saved: the file there cannot be read (%1). Save again to replace it.")
                        .arg(QString::fromStdString(o.readError)),
                    true);
        } else if (!o.writeError.empty()) {
          setStatus(tr("Not saved: %1").arg(QString::fromStdString(o.writeError)), true);
        } else {
          saved_ = true;
          overwriteConfirmed_.clear();
          setStatus(tr("Saved to %1.").arg(path), false);
          emit completeChanged();
          emit saved(path);
        }
        emit stepFinished();
      });
}

}  // namespace ballcloth::widgets
