#include "widgets/common/field_number.h"

#include <QLocale>
#include <cmath>

namespace ballcloth::widgets {
namespace {

QLocale numberLocale() {
  QLocale l;
  l.setNumberOptions(QLocale::OmitGroupSeparator);
  return l;
}

}  // namespace

QString fieldNumberText(double v) { return numberLocale().toString(v, 'g', 10); }

std::optional<double> parseFieldNumber(const QString& s) {
  bool ok = false;
  double v = numberLocale().toDouble(s.trimmed(), &ok);
  if (!ok) v = QLocale::c().toDouble(s.trimmed(), &ok);
  if (!ok || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace ballcloth::widgets
