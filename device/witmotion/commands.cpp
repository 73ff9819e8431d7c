#include "device/witmotion/commands.h"

#include <algorithm>

namespace ballcloth::device::wit {
namespace {

constexpr std::uint8_t kRegSave = 0x00;
constexpr std::uint8_t kRegRate = 0x03;
constexpr std::uint8_t kRegBaud = 0x04;
constexpr std::uint8_t kRegUnlock = 0x69;

Command command(std::uint8_t reg, std::uint8_t lo, std::uint8_t hi) {
  return {0xFF, 0xAA, reg, lo, hi};
}

struct BaudCode {
  int baud;
  std::uint8_t code;
};
constexpr BaudCode kBaudCodes[] = {{4800, 0x01},  {9600, 0x02},   {19200, 0x03}, {38400, 0x04},
                                   {57600, 0x05}, {115200, 0x06}, {230400, 0x07}};
constexpr int kCommonBauds[] = {9600, 115200, 57600, 38400, 19200, 230400, 4800};

}  // namespace

Command unlockCommand() { return command(kRegUnlock, 0x88, 0xB5); }
Command saveCommand() { return command(kRegSave, 0x00, 0x00); }

Command outputRateCommand(OutputRate rate) {
  return command(kRegRate, static_cast<std::uint8_t>(rate), 0x00);
}

std::optional<OutputRate> outputRateForHz(int frequency) {
  for (OutputRate r :
       {OutputRate::k10Hz, OutputRate::k50Hz, OutputRate::k100Hz, OutputRate::k200Hz}) {
    if (hz(r) == frequency) return r;
  }
  return std::nullopt;
}

int hz(OutputRate rate) {
  switch (rate) {
    case OutputRate::k10Hz:
      return 10;
    case OutputRate::k50Hz:
      return 50;
    case OutputRate::k100Hz:
      return 100;
    case OutputRate::k200Hz:
      return 200;
  }
  return 0;
}

std::optional<Command> baudCommand(int baud) {
  for (const BaudCode& b : kBaudCodes) {
    if (b.baud == baud) return command(kRegBaud, b.code, 0x00);
  }
  return std::nullopt;
}

std::span<const int> commonBauds() { return kCommonBauds; }

std::array<std::uint8_t, 15> persistentOutputRateSequence(OutputRate rate) {
  std::array<std::uint8_t, 15> out{};
  const Command parts[] = {unlockCommand(), outputRateCommand(rate), saveCommand()};
  auto it = out.begin();
  for (const Command& c : parts) it = std::copy(c.begin(), c.end(), it);
  return out;
}

}  // namespace ballcloth::device::wit
