// WitMotion configuration commands (docs/hardware.md 6): FF AA <reg> <lo> <hi>. A change is applied
// after unlock (valid about 10 s) and kept over power cycles only after save.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

namespace ballcloth::device::wit {

using Command = std::array<std::uint8_t, 5>;

Command unlockCommand();  // FF AA 69 88 B5
Command saveCommand();    // FF AA 00 00 00

// Output rate register 0x03 values.
enum class OutputRate : std::uint8_t {
  k10Hz = 0x06,
  k50Hz = 0x08,
  k100Hz = 0x09,
  k200Hz = 0x0B,
};
Command outputRateCommand(OutputRate rate);
// The rate for a frequency the device supports exactly, or nothing.
std::optional<OutputRate> outputRateForHz(int hz);
int hz(OutputRate rate);

// Baud register 0x04: 4800 (01), 9600 (02), 19200 (03), 38400 (04), 57600 (05), 115200 (06),
// 230400 (07). Nothing for another rate.
std::optional<Command> baudCommand(int baud);

// The rates auto-detection tries, most likely first: 9600 (current models), 115200 (old JY61),
// then the rest.
std::span<const int> commonBauds();

// The bytes of a full "set rate and keep it" sequence: unlock, rate, save.
std::array<std::uint8_t, 15> persistentOutputRateSequence(OutputRate rate);

}  // namespace ballcloth::device::wit
