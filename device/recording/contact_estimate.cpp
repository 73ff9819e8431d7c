#include "device/recording/contact_estimate.h"

namespace ballcloth::device {

std::string_view toString(ContactEstimate e) {
  switch (e) {
    case ContactEstimate::kGyro:
      return "gyro";
    case ContactEstimate::kKinematic:
      return "kinematic";
    case ContactEstimate::kFused:
      break;
  }
  return "fused";
}

std::optional<ContactEstimate> contactEstimateFromString(std::string_view s) {
  for (ContactEstimate e : kContactEstimates) {
    if (toString(e) == s) return e;
  }
  return std::nullopt;
}

}  // namespace ballcloth::device
