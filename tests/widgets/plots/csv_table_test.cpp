#include "widgets/plots/csv_table.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QTemporaryDir>
#include <cmath>
#include <limits>

#include "tests/widgets/csv_read_support.h"

namespace ballcloth::widgets {
namespace {

// Writes with writeCsv into a fresh folder and returns the file's bytes ("<error: ...>" on failure).
QString written(const QStringList& header, const std::vector<std::vector<double>>& rows) {
  QTemporaryDir dir;
  const QString path = dir.filePath("t.csv");
  if (const QString err = writeCsv(path, header, rows); !err.isEmpty()) return "<error: " + err + ">";
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString("<unreadable>");
}

TEST(CsvTable, WritesHeaderRowsAndEmptyCellsForNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(written({"t_s", "a"}, {{0.005, 1.25}, {0.01, nan}, {123456.789012, -3e-7}}),
            "t_s,a\n0.005,1.25\n0.01,\n123456.789,-3e-07\n");
}

TEST(CsvTable, QuotesHeaderFieldsWithCommasOrQuotes) {
  EXPECT_EQ(written({"t_s", "Xc, reference", "say \"hi\""}, {}),
            "t_s,\"Xc, reference\",\"say \"\"hi\"\"\"\n");
}

TEST(CsvTable, RoundTripsThroughAnIndependentReader) {
  QTemporaryDir dir;
  const QString path = dir.filePath("r.csv");
  std::vector<std::vector<double>> rows;
  for (int i = 0; i < 50; ++i) rows.push_back({i * 0.005, std::sin(i * 0.1) * 10.0});
  ASSERT_EQ(writeCsv(path, {"t_s", "v"}, rows), "");
  const auto t = testing::readCsv(path);
  ASSERT_EQ(t.rows.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_NEAR(t.rows[i][0], rows[i][0], 1e-9);
    EXPECT_NEAR(t.rows[i][1], rows[i][1], 1e-8);  // 10 significant digits
  }
}

TEST(CsvTable, ReportsUnwritablePathsAndRaggedRowsWithoutLeavingAFile) {
  QTemporaryDir dir;
  EXPECT_TRUE(writeCsv(dir.filePath("no/such/dir/x.csv"), {"a"}, {{1}}).contains("cannot write"));
  const QString path = dir.filePath("ragged.csv");
  const QString err = writeCsv(path, {"a", "b"}, {{1, 2}, {3}});
  EXPECT_TRUE(err.contains("row 1")) << err.toStdString();
  EXPECT_FALSE(QFile::exists(path));
}

}  // namespace
}  // namespace ballcloth::widgets
