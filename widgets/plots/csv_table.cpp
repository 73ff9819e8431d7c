#include "widgets/plots/csv_table.h"

#include <QSaveFile>
#include <QTextStream>
#include <cmath>

namespace ballcloth::widgets {

namespace {

QString quoted(const QString& field) {
  if (!field.contains(',') && !field.contains('"') && !field.contains('\n')) return field;
  QString q = field;
  q.replace('"', "\"\"");
  return '"' + q + '"';
}

}  // namespace

QString writeCsv(const QString& path, const QStringList& header,
                 const std::vector<std::vector<double>>& rows) {
  // QSaveFile writes to a temporary and renames on commit, so a failed export leaves no partial file.
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) {
    return QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
  }
  QTextStream out(&file);
  QStringList cells;
  for (const QString& h : header) cells << quoted(h);
  out << cells.join(',') << '\n';
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].size() != static_cast<std::size_t>(header.size())) {
      file.cancelWriting();
      return QStringLiteral("row %1 has %2 values for %3 columns")
          .arg(r)
          .arg(rows[r].size())
          .arg(header.size());
    }
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      if (c > 0) out << ',';
      // 'g' with 10 significant digits: microsecond times over hours, and QString::number ignores
      // the locale, so the decimal point is always '.'.
      if (std::isfinite(rows[r][c])) out << QString::number(rows[r][c], 'g', 10);
    }
    out << '\n';
  }
  out.flush();
  if (!file.commit()) return QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
  return {};
}

}  // namespace ballcloth::widgets
