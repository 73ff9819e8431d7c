// Writes a table of numbers as CSV (RFC 4180 quoting for the header, '.' decimal point whatever the
// locale, empty cells for NaN) so exported plot data loads in pandas, MATLAB or a spreadsheet.
#pragma once

#include <QString>
#include <QStringList>
#include <vector>

namespace ballcloth::widgets {

// rows[i] must have header.size() values. Returns an empty string on success, else an error for a
// person (the file is then not left half-written).
QString writeCsv(const QString& path, const QStringList& header,
                 const std::vector<std::vector<double>>& rows);

}  // namespace ballcloth::widgets
