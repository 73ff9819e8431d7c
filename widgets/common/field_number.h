// Numbers in the editors' text fields: shown in the UI's locale without group separators, read in
// the UI's locale or in C notation (a pasted "0.5" under a comma locale), never as NaN or infinity.
#pragma once

#include <QString>
#include <optional>

namespace ballcloth::widgets {

QString fieldNumberText(double v);
std::optional<double> parseFieldNumber(const QString& s);

}  // namespace ballcloth::widgets
