// Numbers in the model's messages, written the way a person writes them: "29.0 mm", "0.5 Hz",
// "10 deg/s". Plain ASCII with '.' whatever the locale, since these texts go to the CLI, logs and
// files; the GUI words the same data through widgets/common/model_text.h in its own locale.
#pragma once

#include <string>

namespace ballcloth::model {

// The shortest form that keeps the meaningful digits: rounded to 3 significant digits (never
// fewer than the integer part's), trailing zeros dropped: 0.5, 1.02, 10, 29, 1234, 0.0123.
// Magnitudes below 1e-4 or from 1e9 on use an exponent (1.5e-07). NaN and infinities as
// "nan", "inf", "-inf".
std::string numberText(double v);
// A length in mm with one decimal, as travel and amplitudes are read off a ruler: 29.0, -0.5.
std::string mmText(double v);
// The shortest text that reads back as the same double (std::to_chars), for files and command
// lines that must carry a value exactly: 0.1, 0.30000000000000004, 1e-07.
std::string roundTripText(double v);

}  // namespace ballcloth::model
