#include "device/transport/termios_speed.h"

namespace ballcloth::device {
namespace {

struct Entry {
  int baud;
  speed_t speed;
};

constexpr Entry kSpeeds[] = {
    {1200, B1200},       {2400, B2400},       {4800, B4800},       {9600, B9600},
    {19200, B19200},     {38400, B38400},     {57600, B57600},     {115200, B115200},
    {230400, B230400},   {460800, B460800},   {500000, B500000},   {921600, B921600},
    {1000000, B1000000}, {2000000, B2000000}, {3000000, B3000000}, {4000000, B4000000},
};

}  // namespace

std::optional<speed_t> termiosSpeedFor(int baud) {
  for (const Entry& e : kSpeeds) {
    if (e.baud == baud) return e.speed;
  }
  return std::nullopt;
}

int baudFromTermiosSpeed(speed_t speed) {
  for (const Entry& e : kSpeeds) {
    if (e.speed == speed) return e.baud;
  }
  return 0;
}

}  // namespace ballcloth::device
