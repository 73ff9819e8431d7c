#include "device/dynamixel/servo_models.h"

#include <array>

#include "device/dynamixel/control_table.h"

namespace ballcloth::device::dxl {
namespace {

struct Model {
  std::uint16_t number;
  const char* name;
};

constexpr std::array<Model, 16> kModels{{
    {kXm430W210ModelNumber, "XM430-W210"},
    {1020, "XM430-W350"},
    {1010, "XH430-W210"},
    {1000, "XH430-W350"},
    {1060, "XL430-W250"},
    {1090, "2XL430-W250"},
    {1070, "XC430-W150"},
    {1080, "XC430-W240"},
    {1120, "XM540-W270"},
    {1130, "XM540-W150"},
    {1110, "XH540-W270"},
    {1190, "XL330-M077"},
    {1200, "XL330-M288"},
    {30, "MX-28 (Protocol 2.0)"},
    {311, "MX-64 (Protocol 2.0)"},
    {321, "MX-106 (Protocol 2.0)"},
}};

}  // namespace

bool isKnownModel(std::uint16_t modelNumber) {
  for (const Model& m : kModels) {
    if (m.number == modelNumber) return true;
  }
  return false;
}

std::string modelName(std::uint16_t modelNumber) {
  for (const Model& m : kModels) {
    if (m.number == modelNumber) return m.name;
  }
  return "unknown model " + std::to_string(modelNumber);
}

}  // namespace ballcloth::device::dxl
