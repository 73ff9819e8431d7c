#include "widgets/panels/connection_panel.h"

#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

#include "widgets/common/background_tasks.h"
#include "widgets/panels/simulated_bench_editor.h"

namespace ballcloth::widgets {
namespace {

// Dynamixel X bus rates (control table Baud Rate 1..4) and the common WitMotion rates.
constexpr int kServoBauds[] = {57600, 115200, 1000000, 2000000};
constexpr int kImuBauds[] = {9600, 115200};

void selectOrAddPath(QComboBox* box, const std::string& path) {
  const QString p = QString::fromStdString(path);
  const int index = box->findData(p);
  if (index >= 0) {
    box->setCurrentIndex(index);
  } else {
    box->setEditText(p);
  }
}

QString pickedPath(const QComboBox* box) {
  // An item shows a description; its data is the path. Typed text is a path.
  const int index = box->findText(box->currentText());
  if (index >= 0 && box->itemData(index).isValid()) return box->itemData(index).toString();
  return box->currentText().trimmed();
}

}  // namespace

ConnectionPanel::ConnectionPanel(QWidget* parent) : QWidget(parent) {
  tasks_ = new BackgroundTasks(this);
  simulated_ = new QRadioButton(this);
  simulated_->setObjectName(QStringLiteral("connectSimulated"));
  serial_ = new QRadioButton(this);
  serial_->setObjectName(QStringLiteral("connectSerial"));
  simulated_->setChecked(true);
  benchGroup_ = new QGroupBox(this);
  benchGroup_->setObjectName(QStringLiteral("simulatedBench"));
  bench_ = new SimulatedBenchEditor(benchGroup_);
  auto* benchLayout = new QVBoxLayout(benchGroup_);
  benchLayout->addWidget(bench_);
  servoPort_ = new QComboBox(this);
  servoPort_->setEditable(true);
  servoPort_->setObjectName(QStringLiteral("servoPort"));
  imuPort_ = new QComboBox(this);
  imuPort_->setEditable(true);
  imuPort_->setObjectName(QStringLiteral("imuPort"));
  for (QComboBox* box : {servoPort_, imuPort_}) {
    box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    box->setMinimumContentsLength(16);
  }
  servoBaud_ = new QComboBox(this);
  for (int b : kServoBauds) servoBaud_->addItem(QString::number(b), b);
  imuBaud_ = new QComboBox(this);
  imuBaud_->addItem(QString(), 0);  // auto-detect; text set in retranslate()
  for (int b : kImuBauds) imuBaud_->addItem(QString::number(b), b);
  refresh_ = new QPushButton(this);
  connect_ = new QPushButton(this);
  connect_->setObjectName(QStringLiteral("connectButton"));
  disconnect_ = new QPushButton(this);
  state_ = new QLabel(this);
  state_->setWordWrap(true);
  servoLabel_ = new QLabel(this);
  imuLabel_ = new QLabel(this);
  servoBaudLabel_ = new QLabel(this);
  imuBaudLabel_ = new QLabel(this);

  auto* kind = new QHBoxLayout;
  kind->addWidget(simulated_);
  kind->addWidget(serial_);
  kind->addStretch(1);
  auto* form = new QFormLayout;
  form->addRow(servoLabel_, servoPort_);
  form->addRow(servoBaudLabel_, servoBaud_);
  form->addRow(imuLabel_, imuPort_);
  form->addRow(imuBaudLabel_, imuBaud_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(refresh_);
  buttons->addStretch(1);
  buttons->addWidget(connect_);
  buttons->addWidget(disconnect_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(kind);
  layout->addWidget(benchGroup_);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(state_);
  layout->addStretch(1);

  connect(simulated_, &QRadioButton::toggled, this, &ConnectionPanel::updateEnabled);
  connect(refresh_, &QPushButton::clicked, this, &ConnectionPanel::refreshPorts);
  connect(connect_, &QPushButton::clicked, this, &ConnectionPanel::requestConnect);
  connect(bench_, &SimulatedBenchEditor::benchChanged, this, &ConnectionPanel::retranslate);
  connect(disconnect_, &QPushButton::clicked, this, &ConnectionPanel::disconnectRequested);

  retranslate();
  updateEnabled();
}

ConnectionChoice ConnectionPanel::choice() const {
  ConnectionChoice c;
  c.kind = simulated_->isChecked() ? device::HandKind::kSimulated : device::HandKind::kSerial;
  c.serial.servoPort = pickedPath(servoPort_).toStdString();
  c.serial.imuPort = pickedPath(imuPort_).toStdString();
  c.serial.servoBaud = servoBaud_->currentData().toInt();
  c.serial.imuBaud = imuBaud_->currentData().toInt();
  c.bench = bench_->bench();
  return c;
}

void ConnectionPanel::setChoice(const ConnectionChoice& c) {
  (c.kind == device::HandKind::kSerial ? serial_ : simulated_)->setChecked(true);
  selectOrAddPath(servoPort_, c.serial.servoPort);
  selectOrAddPath(imuPort_, c.serial.imuPort);
  if (const int i = servoBaud_->findData(c.serial.servoBaud); i >= 0) servoBaud_->setCurrentIndex(i);
  if (const int i = imuBaud_->findData(c.serial.imuBaud); i >= 0) imuBaud_->setCurrentIndex(i);
  bench_->setBench(c.bench);
  updateEnabled();
}

void ConnectionPanel::requestConnect() {
  // A simulated bench with a bad field does not connect: the field keeps what was typed, and the
  // state line names it.
  if (simulated_->isChecked() && !bench_->error().isEmpty()) {
    state_->setText(bench_->error());
    return;
  }
  emit connectRequested(choice());
}

void ConnectionPanel::setConnected(bool connected, const QString& description) {
  connected_ = connected;
  description_ = description;
  updateEnabled();
  retranslate();
}

void ConnectionPanel::refreshPorts() {
  refresh_->setEnabled(false);
  tasks_->run([] { return device::listPorts(); },
              [this](std::vector<device::PortInfo> ports) {
                ports_ = std::move(ports);
                fillPortPickers();
                refresh_->setEnabled(true);
                emit portsRefreshed();
              });
}

void ConnectionPanel::fillPortPickers() {
  for (QComboBox* box : {servoPort_, imuPort_}) {
    const QString current = pickedPath(box);
    box->clear();
    for (const device::PortInfo& port : ports_) {
      box->addItem(QString::fromStdString(device::describe(port)), QString::fromStdString(port.path));
      box->setItemData(box->count() - 1,
                       tr("%1\nserial number: %2")
                           .arg(QString::fromStdString(port.description),
                                port.serialNumber.empty() ? tr("unknown")
                                                          : QString::fromStdString(port.serialNumber)),
                       Qt::ToolTipRole);
    }
    selectOrAddPath(box, current.toStdString());
  }
}

void ConnectionPanel::updateEnabled() {
  const bool serial = serial_->isChecked();
  for (QWidget* w : std::initializer_list<QWidget*>{servoPort_, imuPort_, servoBaud_, imuBaud_, refresh_}) {
    w->setEnabled(serial && !connected_);
  }
  benchGroup_->setEnabled(!serial && !connected_);
  simulated_->setEnabled(!connected_);
  serial_->setEnabled(!connected_);
  connect_->setEnabled(!connected_);
  disconnect_->setEnabled(connected_);
}

void ConnectionPanel::retranslate() {
  simulated_->setText(tr("Simulated hand"));
  serial_->setText(tr("Bench (serial)"));
  benchGroup_->setTitle(tr("Simulated bench"));
  servoLabel_->setText(tr("Servo port"));
  imuLabel_->setText(tr("IMU port"));
  servoBaudLabel_->setText(tr("Servo baud"));
  imuBaudLabel_->setText(tr("IMU baud"));
  imuBaud_->setItemText(0, tr("Auto-detect"));
  refresh_->setText(tr("Refresh ports"));
  connect_->setText(tr("Connect"));
  disconnect_->setText(tr("Disconnect"));
  state_->setText(connected_ ? tr("Connected: %1").arg(description_) : tr("Not connected"));
}

void ConnectionPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace ballcloth::widgets
