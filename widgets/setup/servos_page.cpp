#include "widgets/setup/servos_page.h"

#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "device/dynamixel/control_table.h"
#include "device/dynamixel/x_series_bauds.h"
#include "device/transport/open_transport.h"
#include "widgets/common/background_tasks.h"

namespace ballcloth::widgets {
namespace {

using device::dxl::SetupError;
using device::dxl::SetupResult;

// Runs f on a bus over port at baud; a port that does not open is a bus failure.
template <class F>
SetupResult onBus(const std::string& port, int baud, F f) {
  auto transport = device::makeTransport(port);
  const device::TransportStatus opened = transport->open(baud);
  if (!opened.ok()) return {SetupError::kBus, opened.message, {}};
  device::dxl::BusClient bus(std::move(transport));
  device::dxl::ServoSetup setup(bus);
  return f(setup);
}

}  // namespace

ServosPage::ServosPage(BenchSetupContext& context, QWidget* parent)
    : QWizardPage(parent), context_(context) {
  setTitle(tr("Servos"));
  setSubTitle(tr("Find the servos at whatever ID and baud they have, then give them the IDs, baud "
                 "and position limits ballcloth expects."));
  tasks_ = new BackgroundTasks(this);

  scanButton_ = new QPushButton(tr("Scan the bus"), this);
  maxId_ = new QSpinBox(this);
  maxId_->setRange(0, device::dxl::kMaxId);
  maxId_->setValue(device::dxl::kMaxId);
  maxId_->setToolTip(tr("The highest ID to wait for after each PING; a lower one scans faster."));
  table_ = new QTableWidget(0, 4, this);
  table_->setHorizontalHeaderLabels({tr("ID"), tr("Model"), tr("Firmware"), tr("Baud")});
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  // Each column as wide as its widest entry ("XM430-W210 (1030)" on one line), the baud column
  // taking what is left.
  for (int column = 0; column < 3; ++column) {
    table_->horizontalHeader()->setSectionResizeMode(column, QHeaderView::ResizeToContents);
  }
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setWordWrap(false);
  table_->verticalHeader()->setVisible(false);
  collisions_ = new QLabel(this);
  collisions_->setWordWrap(true);
  collisions_->setStyleSheet(QStringLiteral("color: #b00020"));
  message_ = new QLabel(this);
  message_->setWordWrap(true);

  newId_ = new QSpinBox(this);
  newId_->setRange(0, device::dxl::kMaxId);
  newBaud_ = new QComboBox(this);
  for (int b : device::dxl::kXSeriesBauds) newBaud_->addItem(QString::number(b), b);
  newBaud_->setCurrentIndex(newBaud_->findData(device::dxl::kDefaultBaud));
  minLimit_ = new QSpinBox(this);
  maxLimit_ = new QSpinBox(this);
  for (QSpinBox* s : {minLimit_, maxLimit_}) s->setRange(0, device::dxl::kMaxPositionTicks);
  maxLimit_->setValue(device::dxl::kMaxPositionTicks);
  setId_ = new QPushButton(tr("Set ID"), this);
  setBaud_ = new QPushButton(tr("Set baud"), this);
  setLimits_ = new QPushButton(tr("Set limits"), this);
  torqueOff_ = new QPushButton(tr("Torque off"), this);
  torqueOff_->setToolTip(tr("The servo goes limp: hold what it carries. ID, baud and limits can "
                            "only be written with torque off."));

  auto* top = new QHBoxLayout;
  top->addWidget(scanButton_);
  top->addWidget(new QLabel(tr("up to ID"), this));
  top->addWidget(maxId_);
  top->addStretch();

  auto* fix = new QGroupBox(tr("Selected servo"), this);
  auto* grid = new QGridLayout(fix);
  grid->addWidget(new QLabel(tr("New ID:"), fix), 0, 0);
  grid->addWidget(newId_, 0, 1);
  grid->addWidget(setId_, 0, 2);
  grid->addWidget(new QLabel(tr("New baud:"), fix), 1, 0);
  grid->addWidget(newBaud_, 1, 1);
  grid->addWidget(setBaud_, 1, 2);
  grid->addWidget(new QLabel(tr("Position limits (ticks):"), fix), 2, 0);
  auto* limits = new QHBoxLayout;
  limits->addWidget(minLimit_);
  limits->addWidget(maxLimit_);
  grid->addLayout(limits, 2, 1);
  grid->addWidget(setLimits_, 2, 2);
  grid->addWidget(torqueOff_, 3, 2);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(table_, 1);
  layout->addWidget(collisions_);
  layout->addWidget(fix);
  layout->addWidget(message_);

  connect(scanButton_, &QPushButton::clicked, this, &ServosPage::scan);
  connect(setId_, &QPushButton::clicked, this, [this] { change(Change::kId); });
  connect(setBaud_, &QPushButton::clicked, this, [this] { change(Change::kBaud); });
  connect(setLimits_, &QPushButton::clicked, this, [this] { change(Change::kLimits); });
  connect(torqueOff_, &QPushButton::clicked, this, [this] { change(Change::kTorqueOff); });
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] { setBusy(busy_); });
  setBusy(false);
}

void ServosPage::initializePage() {
  message_->setText(context_.servoPort.empty()
                        ? tr("Choose the servo bus port on the Ports page first.")
                        : tr("Servo bus: %1. Press Scan the bus.")
                              .arg(QString::fromStdString(context_.servoPort)));
}

void ServosPage::setBusy(bool busy) {
  busy_ = busy;
  const bool selected = !busy && table_->currentRow() >= 0 && !table_->selectedItems().isEmpty();
  scanButton_->setEnabled(!busy);
  for (QPushButton* b : {setId_, setBaud_, setLimits_, torqueOff_}) b->setEnabled(selected);
  emit completeChanged();
}

void ServosPage::scan() {
  if (busy_) return;
  if (context_.servoPort.empty()) {
    message_->setText(tr("Choose the servo bus port on the Ports page first."));
    return;
  }
  setBusy(true);
  table_->setRowCount(0);
  collisions_->clear();
  device::dxl::ScanOptions options;
  options.maxId = maxId_->value();
  // The fingertip servos of the calibration should answer: a scan that misses one (a late reply)
  // pings their baud once more with a longer wait.
  for (const auto& f : context_.calibration.fingers) options.expectedIds.push_back(f.servoId);
  options.retries = 1;
  std::chrono::milliseconds total{0};
  for (int b : options.bauds) total += device::dxl::broadcastPingWait(b, options.maxId);
  message_->setText(tr("Scanning %1 at %2 bauds (about %3 s)…")
                        .arg(QString::fromStdString(context_.servoPort))
                        .arg(options.bauds.size())
                        .arg(static_cast<double>(total.count()) / 1000.0, 0, 'f', 1));
  auto progress = std::make_shared<TaskProgress>();
  tasks_->run(
      [port = context_.servoPort, options, progress] {
        auto transport = device::makeTransport(port);
        return device::dxl::scanBus(*transport, options, [progress] { return progress->cancelled(); });
      },
      [this](device::dxl::ScanResult result) {
        showScan(result);
        setBusy(false);
        emit jobFinished();
      },
      progress);
}

void ServosPage::showScan(const device::dxl::ScanResult& result) {
  scan_ = result;
  scanned_ = true;
  table_->setRowCount(static_cast<int>(result.servos.size()));
  for (int row = 0; row < static_cast<int>(result.servos.size()); ++row) {
    const auto& s = result.servos[static_cast<std::size_t>(row)];
    const QStringList cells{QString::number(s.id),
                            QStringLiteral("%1 (%2)").arg(QString::fromStdString(s.model)).arg(s.modelNumber),
                            QString::number(s.firmware), QString::number(s.baud)};
    for (int c = 0; c < cells.size(); ++c) table_->setItem(row, c, new QTableWidgetItem(cells[c]));
  }
  if (!result.servos.empty()) table_->selectRow(0);
  QStringList lines;
  for (const auto& c : result.collisions) {
    lines << (c.id >= 0 ? tr("Two servos answer at ID %1 (%2 baud).").arg(c.id).arg(c.baud)
                        : tr("Garbled answers at %1 baud: two servos may share an ID.").arg(c.baud));
  }
  if (!lines.isEmpty()) {
    lines << tr("Connect one servo at a time, scan, and give each its own ID; then connect them "
                "together again.");
  }
  collisions_->setText(lines.join(QLatin1Char('\n')));
  QStringList bauds;
  for (int b : result.baudsTried) bauds << QString::number(b);
  if (!result.failure.ok()) {
    message_->setText(tr("The servo bus port could not be opened. Check the port on the Ports "
                         "page, that no other program holds it, and your permission to use it."));
  } else if (result.servos.empty()) {
    message_->setText(tr("No servo answered at any baud (tried %1). Check the servos' power, the "
                         "bus cable and the adapter.")
                          .arg(bauds.join(QStringLiteral(", "))));
  } else {
    message_->setText(tr("%n servo(s) found in %1 s (tried %2 baud).", nullptr,
                         static_cast<int>(result.servos.size()))
                          .arg(result.elapsedS, 0, 'f', 1)
                          .arg(bauds.join(QStringLiteral(", "))));
    int late = 0;
    for (const auto& r : result.retries) late += static_cast<int>(r.foundIds.size());
    if (late > 0) {
      message_->setText(
          message_->text() + QLatin1Char(' ') +
          tr("%n servo(s) answered only when pinged again with a longer wait.", nullptr, late));
    }
    if (fingerBaud() == 0) {
      QStringList ids;
      for (const auto& f : context_.calibration.fingers) ids << QString::number(f.servoId);
      message_->setText(message_->text() + QLatin1Char(' ') +
                        tr("ballcloth expects servos %1 at one baud: give the servos these IDs.")
                            .arg(ids.join(QStringLiteral(", "))));
    }
  }
}

void ServosPage::change(Change what) {
  const int row = table_->currentRow();
  if (busy_ || row < 0 || row >= static_cast<int>(scan_.servos.size())) return;
  const auto servo = scan_.servos[static_cast<std::size_t>(row)];
  const int newId = newId_->value();
  const int newBaud = newBaud_->currentData().toInt();
  const int minTicks = minLimit_->value();
  const int maxTicks = maxLimit_->value();
  const int value = what == Change::kId ? newId : what == Change::kBaud ? newBaud : 0;
  setBusy(true);
  message_->setText(tr("Talking to servo %1…").arg(servo.id));
  tasks_->run(
      [port = context_.servoPort, servo, what, newId, newBaud, minTicks, maxTicks] {
        return onBus(port, servo.baud, [&](device::dxl::ServoSetup& setup) {
          switch (what) {
            case Change::kId:
              return setup.setId(servo.id, static_cast<std::uint8_t>(newId));
            case Change::kBaud:
              return setup.setBaud(servo.id, newBaud);
            case Change::kLimits:
              return setup.setLimits(servo.id, minTicks, maxTicks);
            case Change::kTorqueOff:
              break;
          }
          return setup.setTorque(servo.id, false);
        });
      },
      [this, what, row, value](SetupResult result) {
        showChange(what, row, result, value);
        setBusy(false);
        emit jobFinished();
      });
}

void ServosPage::showChange(Change what, int row, const SetupResult& result, int value) {
  message_->setText(describe(result));
  message_->setToolTip(QString::fromStdString(result.ok() ? result.verified : result.message));
  if (!result.ok() || row >= static_cast<int>(scan_.servos.size())) return;
  auto& servo = scan_.servos[static_cast<std::size_t>(row)];
  if (what == Change::kId) {
    servo.id = static_cast<std::uint8_t>(value);
    table_->item(row, 0)->setText(QString::number(value));
  } else if (what == Change::kBaud) {
    servo.baud = value;
    table_->item(row, 3)->setText(QString::number(value));
  }
}

QString ServosPage::describe(const SetupResult& result) const {
  switch (result.error) {
    case SetupError::kNone:
      return tr("Done, and checked: the servo answers as set.");
    case SetupError::kTorqueOn:
      return tr("The servo's torque is on: ID, baud and limits can only be written with torque "
                "off. Press Torque off (the servo goes limp: hold what it carries) and try again.");
    case SetupError::kIdTaken:
      return tr("Another servo already answers at that ID: choose a free one.");
    case SetupError::kInvalidArgument:
      return tr("That value is not possible: the limits need 0 ≤ min ≤ max ≤ 4095, and a new ID "
                "or baud must differ from the present one.");
    case SetupError::kNotVerified:
      return tr("The change went out, but the servo does not answer as set: scan the bus to "
                "find it.");
    case SetupError::kBus:
      break;
  }
  return tr("The servo did not answer. Check its power and cable, or scan the bus again.");
}

int ServosPage::fingerBaud() const {
  for (const auto& candidate : scan_.servos) {
    bool all = true;
    for (const auto& finger : context_.calibration.fingers) {
      bool found = false;
      for (const auto& s : scan_.servos) {
        if (s.id == finger.servoId && s.baud == candidate.baud) found = true;
      }
      all = all && found;
    }
    if (all) return candidate.baud;
  }
  return 0;
}

bool ServosPage::isComplete() const {
  return !busy_ && scanned_ && scan_.collisions.empty() && fingerBaud() > 0;
}

bool ServosPage::validatePage() {
  const int baud = fingerBaud();
  if (baud <= 0 || !scan_.collisions.empty()) return false;
  context_.servoBaud = baud;
  return true;
}

}  // namespace ballcloth::widgets
