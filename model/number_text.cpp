#include "model/number_text.h"

#include <sstream>

namespace ballcloth::model {

std::string numberText(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace ballcloth::model
