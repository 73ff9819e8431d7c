// ForwardingTransport: a Transport that forwards every call to one it does not own, and closes it
// when destroyed. A driver that makes a new transport for each (re)connect (the serial hand's
// transportFactory) is given one of these, so that the test's device and fault injector stay the
// same across reconnects and the test keeps its hands on them. The target must outlive it.
#pragma once

#include "device/transport/transport.h"

namespace ballcloth::device {

class ForwardingTransport final : public Transport {
 public:
  explicit ForwardingTransport(Transport& target) : target_(target) {}
  // Closing the port is what dropping a real transport does.
  ~ForwardingTransport() override { target_.close(); }
  ForwardingTransport(const ForwardingTransport&) = delete;
  ForwardingTransport& operator=(const ForwardingTransport&) = delete;

  std::string path() const override { return target_.path(); }
  TransportStatus open(int baud) override { return target_.open(baud); }
  TransportStatus setBaud(int baud) override { return target_.setBaud(baud); }
  int baud() const override { return target_.baud(); }
  void close() override { target_.close(); }
  bool isOpen() const override { return target_.isOpen(); }
  IoResult write(std::span<const std::uint8_t> bytes) override { return target_.write(bytes); }
  IoResult read(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override {
    return target_.read(buffer, timeout);
  }
  void flushInput() override { target_.flushInput(); }
  TransportStatus lastError() const override { return target_.lastError(); }

 private:
  Transport& target_;
};

}  // namespace ballcloth::device
