#include "widgets/setup/ports_page.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "widgets/common/background_tasks.h"

namespace ballcloth::widgets {

PortsPage::PortsPage(BenchSetupContext& context, QWidget* parent)
    : QWizardPage(parent), context_(context) {
  setTitle(tr("Ports"));
  setSubTitle(tr("Choose the port of the servo bus (the USB adapter of the Dynamixel servos) and "
                 "the port of the IMU. A simulator's link can be typed in."));
  servoPort_ = new QComboBox(this);
  imuPort_ = new QComboBox(this);
  for (QComboBox* box : {servoPort_, imuPort_}) {
    box->setEditable(true);
    box->setMinimumWidth(420);
    box->setInsertPolicy(QComboBox::NoInsert);
  }
  servoSerial_ = new QLabel(this);
  imuSerial_ = new QLabel(this);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: #b00020"));
  refresh_ = new QPushButton(tr("Refresh list"), this);
  tasks_ = new BackgroundTasks(this);

  auto* form = new QFormLayout;
  form->addRow(tr("Servo bus port:"), servoPort_);
  form->addRow(tr("USB serial number:"), servoSerial_);
  form->addRow(tr("IMU port:"), imuPort_);
  form->addRow(tr("USB serial number:"), imuSerial_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(refresh_);
  buttons->addStretch();
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(message_);
  layout->addStretch();

  connect(refresh_, &QPushButton::clicked, this, &PortsPage::refresh);
  const auto updateSerials = [this] {
    const QString servo = serialFor(servoPort_);
    const QString imu = serialFor(imuPort_);
    servoSerial_->setText(servo.isEmpty() ? tr("none (not a USB port, or not listed)") : servo);
    imuSerial_->setText(imu.isEmpty() ? tr("none (not a USB port, or not listed)") : imu);
  };
  connect(servoPort_, &QComboBox::currentTextChanged, this, updateSerials);
  connect(imuPort_, &QComboBox::currentTextChanged, this, updateSerials);
  updateSerials();
}

void PortsPage::initializePage() {
  servoPort_->setEditText(QString::fromStdString(context_.servoPort));
  imuPort_->setEditText(QString::fromStdString(context_.imuPort));
  message_->clear();
  refresh();
}

void PortsPage::refresh() {
  refresh_->setEnabled(false);
  tasks_->run([] { return device::listPorts(); },
              [this](std::vector<device::PortInfo> ports) {
                refresh_->setEnabled(true);
                showPorts(ports);
              });
}

void PortsPage::showPorts(const std::vector<device::PortInfo>& ports) {
  ports_ = ports;
  for (QComboBox* box : {servoPort_, imuPort_}) {
    const QString typed = box->currentText();
    box->blockSignals(true);
    box->clear();
    for (const device::PortInfo& p : ports_) {
      box->addItem(QString::fromStdString(device::describe(p)), QString::fromStdString(p.path));
    }
    box->setEditText(typed);
    box->blockSignals(false);
  }
  servoPort_->currentTextChanged(servoPort_->currentText());
  if (ports_.empty()) {
    message_->setText(tr("No serial ports are listed. Type the port's path (a simulator's link is "
                         "not listed)."));
  } else {
    message_->clear();
  }
}

QString PortsPage::serialFor(const QComboBox* box) const {
  const QString text = box->currentText().trimmed();
  for (const device::PortInfo& p : ports_) {
    if (QString::fromStdString(p.path) == text || QString::fromStdString(device::describe(p)) == text) {
      return QString::fromStdString(p.serialNumber);
    }
  }
  return {};
}

// A chosen list entry reads as its description; the path is its data.
static QString pathIn(const QComboBox* box) {
  const QString text = box->currentText().trimmed();
  const int index = box->findText(text);
  return index >= 0 ? box->itemData(index).toString() : text;
}

bool PortsPage::validatePage() {
  const QString servo = pathIn(servoPort_);
  const QString imu = pathIn(imuPort_);
  if (servo.isEmpty()) {
    message_->setText(tr("Choose or type the servo bus port."));
    return false;
  }
  if (!imu.isEmpty() && imu == servo) {
    message_->setText(tr("The servo bus and the IMU need two different ports."));
    return false;
  }
  message_->clear();
  context_.servoPort = servo.toStdString();
  context_.servoPortSerial = serialFor(servoPort_).toStdString();
  context_.imuPort = imu.toStdString();
  context_.imuPortSerial = serialFor(imuPort_).toStdString();
  return true;
}

}  // namespace ballcloth::widgets
