#include "device/run/sweep_table.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace ballcloth::device {
namespace {

SweepRow row(double target, int repeat, bool closed, double radius) {
  SweepRow r;
  r.targetDegPerS = target;
  r.repeat = repeat;
  r.closedLoop = closed;
  r.fHz = 0.5;
  r.radiusMm = radius;
  r.radiusPlannedMm = 0.1 + radius;
  r.spinDegPerS = target * 0.97;
  r.spinPlannedDegPerS = target;
  r.session = "/tmp/runs/w1-open-1/20260101-000000";
  return r;
}

TEST(SweepTable, RoundTripsEveryColumnExactly) {
  std::vector<SweepRow> rows = {row(0.06, 1, false, 0.123456789012345),
                                row(15.0, 2, true, 1.0 / 3.0)};
  rows[1].radiusTrueMm = 1.0 / 7.0;  // a simulated run; the first is a bench's, without truth
  rows[1].spinTrueDegPerS = 14.2;
  const std::string text = formatSweepCsv(rows);
  EXPECT_EQ(text.substr(0, text.find('\n')), kSweepCsvHeader);
  const SweepCsv back = parseSweepCsv(text);
  ASSERT_TRUE(back.ok) << back.error;
  ASSERT_EQ(back.rows.size(), 2U);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(back.rows[i].targetDegPerS, rows[i].targetDegPerS);
    EXPECT_EQ(back.rows[i].repeat, rows[i].repeat);
    EXPECT_EQ(back.rows[i].closedLoop, rows[i].closedLoop);
    EXPECT_EQ(back.rows[i].fHz, rows[i].fHz);
    EXPECT_EQ(back.rows[i].radiusMm, rows[i].radiusMm);
    EXPECT_EQ(back.rows[i].radiusPlannedMm, rows[i].radiusPlannedMm);
    EXPECT_EQ(back.rows[i].spinDegPerS, rows[i].spinDegPerS);
    EXPECT_EQ(back.rows[i].spinPlannedDegPerS, rows[i].spinPlannedDegPerS);
    EXPECT_EQ(back.rows[i].radiusTrueMm, rows[i].radiusTrueMm);
    EXPECT_EQ(back.rows[i].spinTrueDegPerS, rows[i].spinTrueDegPerS);
    EXPECT_EQ(back.rows[i].session, rows[i].session);
  }
  EXPECT_NE(text.find(",14.2,/tmp/runs"), std::string::npos) << text;
  EXPECT_NE(text.find(",0.06,,,/tmp/runs"), std::string::npos) << text;
}

// A table written before the truth columns reads, its rows without a truth.
TEST(SweepTable, ATableWithoutTheTruthColumnsStillReads) {
  std::string text(kSweepCsvHeaderWithoutTruth);
  text += "\n1,1,0,0.5,2.5,2.75,0.9,1,/tmp/s\n";
  const SweepCsv old = parseSweepCsv(text);
  ASSERT_TRUE(old.ok) << old.error;
  ASSERT_EQ(old.rows.size(), 1U);
  EXPECT_EQ(old.rows[0].radiusMm, 2.5);
  EXPECT_FALSE(old.rows[0].radiusTrueMm.has_value());
  EXPECT_EQ(old.rows[0].session, "/tmp/s");
  std::string mixedText(kSweepCsvHeaderWithoutTruth);
  mixedText += "\n1,1,0,0.5,2.5,2.75,0.9,1,2,1,/tmp/s\n";
  const SweepCsv mixed = parseSweepCsv(mixedText);
  EXPECT_FALSE(mixed.ok);
  EXPECT_EQ(mixed.error, "line 2: expected 9 fields, got 11");
}

TEST(SweepTable, DamagedLinesAreRefusedNamingTheLineAndColumn) {
  std::string header(kSweepCsvHeader);
  header += "\n";
  std::string badNumber = header;
  badNumber += "1,1,0,0.5,abc,1,1,1,,,s\n";
  SweepCsv r = parseSweepCsv(badNumber);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "line 2: radius_mm is not a finite number: abc");
  std::string badLoop = header;
  badLoop += "1,1,2,0.5,1,1,1,1,,,s\n";
  r = parseSweepCsv(badLoop);
  EXPECT_EQ(r.error, "line 2: closed_loop is not 0 or 1: 2");
  std::string shortLine = header;
  shortLine += "1,1,0\n";
  r = parseSweepCsv(shortLine);
  EXPECT_EQ(r.error, "line 2: expected 11 fields, got 3");
  std::string badTruth = header;
  badTruth += "1,1,0,0.5,1,1,1,1,nan,,s\n";
  r = parseSweepCsv(badTruth);
  EXPECT_EQ(r.error, "line 2: radius_true_mm is not a finite number: nan");
  r = parseSweepCsv("target,repeat\n");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error.rfind("line 1: the header", 0), 0U) << r.error;
  r = parseSweepCsv("");
  EXPECT_FALSE(r.ok);
}

// A second sweep into the same folder: its series replace the same (target, loop), others stay.
TEST(SweepTable, MergeReplacesTheSeriesOfTheNewRunsAndKeepsTheRest) {
  const std::vector<SweepRow> old = {row(1, 1, false, 1.0), row(1, 2, false, 1.1),
                                     row(1, 3, false, 1.2), row(5, 1, false, 5.0)};
  const std::vector<SweepRow> added = {row(1, 1, false, 9.0), row(1, 1, true, 8.0)};
  const std::vector<SweepRow> merged = mergeSweepRows(old, added);
  ASSERT_EQ(merged.size(), 3U);
  EXPECT_EQ(merged[0].radiusMm, 9.0);  // open 1 deg/s: the new single repeat only
  EXPECT_EQ(merged[1].radiusMm, 5.0);  // open 5 deg/s: kept
  EXPECT_TRUE(merged[2].closedLoop);
  EXPECT_EQ(merged[2].radiusMm, 8.0);
}

TEST(SweepTable, WritesAndReadsAFileAndAnAbsentFileIsAnEmptyTable) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("ballcloth-sweep-table-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "sweep.csv";
  SweepCsv absent = readSweepCsv(file);
  EXPECT_TRUE(absent.ok);
  EXPECT_TRUE(absent.rows.empty());
  ASSERT_EQ(writeSweepCsv(file, {row(2, 1, false, 2.0)}), "");
  EXPECT_FALSE(std::filesystem::exists(dir / "sweep.csv.tmp"));
  const SweepCsv back = readSweepCsv(file);
  ASSERT_TRUE(back.ok) << back.error;
  ASSERT_EQ(back.rows.size(), 1U);
  { std::ofstream(file, std::ios::app) << "x\n"; }
  const SweepCsv damaged = readSweepCsv(file);
  EXPECT_FALSE(damaged.ok);
  EXPECT_EQ(damaged.error.rfind(file.string() + ", line 3", 0), 0U) << damaged.error;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ballcloth::device
