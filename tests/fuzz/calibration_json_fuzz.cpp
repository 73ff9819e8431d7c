// libFuzzer target for the fingertip calibration loader (device/dynamixel/fingertip_calibration.h):
// any text must be either refused with a message or accepted as a valid calibration that survives a
// save/load round trip unchanged. Traps otherwise.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "device/dynamixel/fingertip_calibration.h"

using namespace ballcloth::device::dxl;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const CalibrationLoad load = parseCalibrationJson(text);
  if (!load.calibration) {
    if (load.error.empty()) __builtin_trap();
    return 0;
  }
  if (validate(*load.calibration)) __builtin_trap();
  const CalibrationLoad again = parseCalibrationJson(toJson(*load.calibration));
  if (!again.calibration) __builtin_trap();
  for (std::size_t i = 0; i < 2; ++i) {
    const FingerCalibration& a = load.calibration->fingers[i];
    const FingerCalibration& b = again.calibration->fingers[i];
    if (a.servoId != b.servoId || a.zeroTicks != b.zeroTicks || a.sign != b.sign ||
        a.mmPerTick != b.mmPerTick) {
      __builtin_trap();
    }
  }
  return 0;
}
