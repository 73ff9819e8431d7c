#include "csv_read_support.h"

#include <QFile>
#include <limits>

namespace ballcloth::widgets::testing {

CsvTable readCsv(const QString& path) {
  CsvTable t;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) return t;
  const QStringList lines = QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
  if (lines.isEmpty()) return t;
  t.header = lines.front().split(',');
  for (int i = 1; i < lines.size(); ++i) {
    std::vector<double> row;
    for (const QString& cell : lines[i].split(',')) {
      row.push_back(cell.isEmpty() ? std::numeric_limits<double>::quiet_NaN() : cell.toDouble());
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace ballcloth::widgets::testing
