// Reads back the CSV files the plots export, independently of the writer (plain line splitting).
#pragma once

#include <QString>
#include <QStringList>
#include <vector>

namespace ballcloth::widgets::testing {

struct CsvTable {
  QStringList header;
  std::vector<std::vector<double>> rows;  // empty cells read as NaN
};

CsvTable readCsv(const QString& path);

}  // namespace ballcloth::widgets::testing
