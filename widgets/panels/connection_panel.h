// Connection: the simulated hand, with its bench model (SimulatedBenchEditor), or the bench's
// serial devices. The port pickers list what the
// system has (device::listPorts(), on a background thread) with description and USB serial
// number; the fields stay editable so a pseudo-terminal from ballcloth-sim can be typed in. The
// panel only asks: the app's hand controller connects.
#pragma once

#include <QWidget>
#include <vector>

#include "device/hand/hand.h"
#include "device/hand/hand_factory.h"
#include "device/simulation/bench_model.h"
#include "device/transport/port_list.h"

class QComboBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QRadioButton;

namespace ballcloth::widgets {

class BackgroundTasks;
class SimulatedBenchEditor;

struct ConnectionChoice {
  device::HandKind kind = device::HandKind::kSimulated;  // kSimulated or kSerial
  device::SerialHandPorts serial;
  device::BenchModel bench;  // kSimulated: how the simulated bench departs from the model
};

class ConnectionPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ConnectionPanel(QWidget* parent = nullptr);

  ConnectionChoice choice() const;
  void setChoice(const ConnectionChoice& c);
  // What the controller reports: connected or not, and a line describing the hand.
  void setConnected(bool connected, const QString& description);

  const std::vector<device::PortInfo>& ports() const { return ports_; }
  SimulatedBenchEditor* benchEditor() const { return bench_; }

 public slots:
  void refreshPorts();

 signals:
  void connectRequested(const ballcloth::widgets::ConnectionChoice& choice);
  void disconnectRequested();
  void portsRefreshed();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void requestConnect();
  void fillPortPickers();
  void updateEnabled();
  void retranslate();

  QRadioButton* simulated_ = nullptr;
  QRadioButton* serial_ = nullptr;
  QGroupBox* benchGroup_ = nullptr;
  SimulatedBenchEditor* bench_ = nullptr;
  QComboBox* servoPort_ = nullptr;
  QComboBox* imuPort_ = nullptr;
  QComboBox* servoBaud_ = nullptr;
  QComboBox* imuBaud_ = nullptr;
  QPushButton* refresh_ = nullptr;
  QPushButton* connect_ = nullptr;
  QPushButton* disconnect_ = nullptr;
  QLabel* state_ = nullptr;
  QLabel* servoLabel_ = nullptr;
  QLabel* imuLabel_ = nullptr;
  QLabel* servoBaudLabel_ = nullptr;
  QLabel* imuBaudLabel_ = nullptr;
  BackgroundTasks* tasks_ = nullptr;
  std::vector<device::PortInfo> ports_;
  bool connected_ = false;
  QString description_;
};

}  // namespace ballcloth::widgets
