// SerialPortTransport: a Transport for real serial ports (/dev/ttyUSB*, /dev/ttyACM*,
// /dev/rfcomm*) on libserialport: port lookup, exclusive open, 8N1 raw set-up without flow control,
// reads with timeouts. libserialport stays an implementation detail (only the .cpp includes it).
#pragma once

#include <memory>
#include <mutex>

#include "device/transport/transport.h"

namespace ballcloth::device {

class SerialPortTransport final : public Transport {
 public:
  explicit SerialPortTransport(std::string path);
  ~SerialPortTransport() override;
  SerialPortTransport(const SerialPortTransport&) = delete;
  SerialPortTransport& operator=(const SerialPortTransport&) = delete;

  std::string path() const override;
  TransportStatus open(int baud) override;
  TransportStatus setBaud(int baud) override;
  int baud() const override;
  void close() override;
  bool isOpen() const override;
  IoResult write(std::span<const std::uint8_t> bytes) override;
  IoResult read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override;
  void flushInput() override;
  TransportStatus lastError() const override;
  int nativeHandle() const override;

 private:
  struct Port;  // wraps sp_port*
  TransportError fail(TransportError error, const std::string& what);

  std::string path_;
  std::unique_ptr<Port> port_;
  int baud_ = 0;
  mutable std::mutex errorMutex_;
  TransportStatus lastError_;
};

}  // namespace ballcloth::device
