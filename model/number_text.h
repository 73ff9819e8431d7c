// Numbers in the model's error messages: 6 significant digits, the way a person reads them.
#pragma once

#include <string>

namespace ballcloth::model {

std::string numberText(double v);

}  // namespace ballcloth::model
