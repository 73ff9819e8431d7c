// Which estimate of the contact point a run tracks by and learns from (docs/model.md section 5.7):
// the gyro's dead reckoning Xce, the kinematic contact Xck (the equilibrium at the measured
// fingertip heights) or the fused one Xcf (Xck's position, the gyro's fast motion). Plain data a
// session records (session.json), so it lives with the recording.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace ballcloth::device {

enum class ContactEstimate { kFused, kGyro, kKinematic };

inline constexpr std::array<ContactEstimate, 3> kContactEstimates = {
    ContactEstimate::kFused, ContactEstimate::kGyro, ContactEstimate::kKinematic};

// "fused" | "gyro" | "kinematic"
std::string_view toString(ContactEstimate e);
std::optional<ContactEstimate> contactEstimateFromString(std::string_view s);

}  // namespace ballcloth::device
