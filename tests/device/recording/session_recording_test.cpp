#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "device/recording/session_reader.h"
#include "device/recording/session_writer.h"
#include "tests/device/recording/session_rows_support.h"

namespace ballcloth::device {
namespace {

namespace fs = std::filesystem;

SessionRow makeRow(int i) { return makeTestRow(i); }
fs::path freshDir(const std::string& name) { return freshTestDir(name); }

TEST(SessionRecording, WriteReadRoundTripIsExact) {
  const fs::path dir = freshDir("roundtrip");
  SessionInfo info;
  info.parameters = SessionParameters{};
  info.parameters->params.R = 25.0;
  info.plan = SessionPlan{};
  info.plan->plan.kind = PlanKind::kOrbit;
  info.hasTruth = true;
  SessionWriter w;
  ASSERT_EQ(w.open(dir, info), "");
  for (int i = 0; i < 500; ++i) ASSERT_TRUE(w.append(makeRow(i)));
  SessionSummary summary;
  summary.samples = 500;
  w.close(summary);

  const RecordedSession s = readSession(dir);
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_FALSE(s.samples.tornLastLine);
  EXPECT_TRUE(s.samples.hasTruth);
  ASSERT_EQ(s.samples.rows.size(), 500u);
  for (int i = 0; i < 500; ++i) {
    SCOPED_TRACE(i);
    expectSameRow(s.samples.rows[i], makeRow(i));
  }
  const SessionManifest& m = s.manifest;
  EXPECT_EQ(m.schemaVersion, kSessionSchemaVersion);
  ASSERT_TRUE(m.plan && m.parameters && m.summary && m.rows);
  EXPECT_EQ(m.plan->plan.kind, PlanKind::kOrbit);
  EXPECT_EQ(m.parameters->params.R, 25.0);
  EXPECT_EQ(m.summary->samples, 500);
  EXPECT_EQ(*m.rows, 500);
  EXPECT_FALSE(m.programVersion.empty());
  EXPECT_FALSE(m.startTime.empty());
  EXPECT_TRUE(m.endTime.has_value());
  EXPECT_EQ(m.columns.size(), kSessionColumns.size() + kSessionTruthColumns.size());
  fs::remove_all(dir);
}

// A hand that corrected its IMU records the raw readings beside the corrected ones and the
// correction in session.json; both read back exactly, after the truth columns.
TEST(SessionRecording, KeepsTheRawImuReadingsAndTheCorrection) {
  const fs::path dir = freshDir("raw");
  SessionInfo info;
  info.hasTruth = true;
  ImuCorrection c;
  c.gyroBiasDps = {0.5, -0.3, 0.2};
  c.mountRollDeg = 3.0;
  info.imuCorrection = c;
  SessionWriter w;
  ASSERT_EQ(w.open(dir, info), "");
  for (int i = 0; i < 20; ++i) {
    SessionRow row = makeRow(i);
    applyImuCorrection(c, row.sample);
    ASSERT_TRUE(w.append(row));
  }
  w.close(SessionSummary{});
  const RecordedSession s = readSession(dir);
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_TRUE(s.samples.hasTruth);
  EXPECT_TRUE(s.samples.hasRawImu);
  ASSERT_EQ(s.samples.rows.size(), 20u);
  for (int i = 0; i < 20; ++i) {
    SessionRow want = makeRow(i);
    applyImuCorrection(c, want.sample);
    const Sample& got = s.samples.rows[i].sample;
    EXPECT_EQ(got.gyroDps, want.sample.gyroDps) << i;
    EXPECT_EQ(got.gyroRawDps, makeRow(i).sample.gyroDps) << i;
    EXPECT_EQ(got.accRawG, makeRow(i).sample.accG) << i;
    EXPECT_EQ(s.samples.rows[i].truth->XcMm, want.truth->XcMm) << i;
  }
  ASSERT_TRUE(s.manifest.imuCorrection);
  EXPECT_EQ(*s.manifest.imuCorrection, c);
  EXPECT_EQ(s.manifest.columns.size(),
            kSessionColumns.size() + kSessionTruthColumns.size() + kSessionRawImuColumns.size());
  fs::remove_all(dir);
}

// A run with a feedback loop records the contact path it commanded after every other group; it
// reads back exactly, and a row without a command (nan,nan) reads back without one.
TEST(SessionRecording, KeepsTheCommandedPathAfterTheOtherGroups) {
  const fs::path dir = freshDir("command");
  SessionInfo info;
  info.hasTruth = true;
  info.imuCorrection = ImuCorrection{};
  info.hasCommand = true;
  SessionWriter w;
  ASSERT_EQ(w.open(dir, info), "");
  std::vector<SessionRow> written;
  for (int i = 0; i < 30; ++i) {
    SessionRow row = makeRow(i);
    if (i != 7) row.commandMm = Eigen::Vector2d(row.XcrMm.x() / 3.0, -1e-310 * i);
    ASSERT_TRUE(w.append(row));
    written.push_back(row);
  }
  w.close(SessionSummary{});
  const std::string text = slurp(dir / "samples.csv");
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_TRUE(header.ends_with(",acc_raw_z_g,Xcc_mm,Ycc_mm")) << header;
  const RecordedSession s = readSession(dir);
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_TRUE(s.samples.hasTruth);
  EXPECT_TRUE(s.samples.hasRawImu);
  EXPECT_TRUE(s.samples.hasCommand);
  ASSERT_EQ(s.samples.rows.size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    SCOPED_TRACE(i);
    expectSameRow(s.samples.rows[i], written[i]);
  }
  EXPECT_FALSE(s.samples.rows[7].commandMm.has_value());
  EXPECT_EQ(s.manifest.columns.size(), kSessionColumns.size() + kSessionTruthColumns.size() +
                                           kSessionRawImuColumns.size() +
                                           kSessionCommandColumns.size());
  EXPECT_EQ(s.manifest.schemaVersion, kSessionSchemaVersion);
  fs::remove_all(dir);
}

// An open-loop run writes no command columns, and its rows read back without a command.
TEST(SessionRecording, AnOpenLoopRunHasNoCommandColumns) {
  const fs::path dir = freshDir("no-command");
  SessionWriter w;
  ASSERT_EQ(w.open(dir, SessionInfo{}), "");
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(w.append(makeRow(i)));
  w.close();
  EXPECT_EQ(slurp(dir / "samples.csv").find("Xcc_mm"), std::string::npos);
  const RecordedSession s = readSession(dir);
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_FALSE(s.samples.hasCommand);
  for (const SessionRow& row : s.samples.rows) EXPECT_FALSE(row.commandMm.has_value());
  fs::remove_all(dir);
}

TEST(SessionRecording, CsvIsPlainWithOneHeaderLineAndUnits) {
  const fs::path dir = freshDir("plain");
  SessionWriter w;
  ASSERT_EQ(w.open(dir, SessionInfo{}), "");
  w.append(makeRow(0));
  w.close();
  const std::string text = slurp(dir / "samples.csv");
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_EQ(header,
            "t_s,z1_cmd_mm,z2_cmd_mm,z1_mm,z2_mm,gyro_x_dps,gyro_y_dps,gyro_z_dps,acc_x_g,acc_y_g,"
            "acc_z_g,roll_deg,pitch_deg,yaw_deg,Xcr_mm,Ycr_mm,Xce_mm,Yce_mm");
  // Numbers only after the header: digits, signs, points, exponents and commas.
  const std::string body = text.substr(header.size() + 1);
  EXPECT_EQ(body.find_first_not_of("0123456789.-+e,\n"), std::string::npos) << body;
  fs::remove_all(dir);
}

TEST(SessionRecording, RefusesAnExistingRecording) {
  const fs::path dir = freshDir("exists");
  SessionWriter a, b;
  ASSERT_EQ(a.open(dir, SessionInfo{}), "");
  EXPECT_NE(b.open(dir, SessionInfo{}).find("already holds a recording"), std::string::npos);
  a.close();
  fs::remove_all(dir);
}

TEST(SessionRecording, FlushesWhileOpen) {
  const fs::path dir = freshDir("flush");
  SessionWriter w;
  ASSERT_EQ(w.open(dir, SessionInfo{}), "");
  const auto headerSize = fs::file_size(dir / "samples.csv");
  EXPECT_GT(headerSize, 0u) << "the header is on disk at once";
  for (int i = 0; i < 10; ++i) w.append(makeRow(i));
  // Rows reach the disk within a second of wall time, while the writer stays open.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  w.append(makeRow(10));
  const auto size = fs::file_size(dir / "samples.csv");
  EXPECT_GT(size, headerSize);
  const SamplesCsv onDisk = parseSamplesCsv(slurp(dir / "samples.csv"));
  ASSERT_TRUE(onDisk.ok) << onDisk.error;
  EXPECT_EQ(onDisk.rows.size(), 11u);
  // flushIfDue() from a caller's poll also flushes without a new row.
  w.append(makeRow(11));
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  w.flushIfDue();
  EXPECT_EQ(parseSamplesCsv(slurp(dir / "samples.csv")).rows.size(), 12u);
  w.close();
  fs::remove_all(dir);
}

std::string csvWithRows(int n) {
  std::string text;
  for (auto c : kSessionColumns) text += (text.empty() ? "" : ",") + std::string(c);
  text += '\n';
  for (int i = 1; i <= n; ++i) {
    text += std::to_string(0.02 * i);
    for (int f = 1; f < 18; ++f) text += ",0.5";
    text += '\n';
  }
  return text;
}

TEST(SessionRecording, ReaderRefusesADamagedLineWithItsNumber) {
  std::string text = csvWithRows(5);
  // Damage line 4 (header is line 1): a field that is not a number.
  std::size_t pos = 0;
  for (int i = 0; i < 3; ++i) pos = text.find('\n', pos) + 1;
  text.replace(text.find("0.5", pos), 3, "0.x");
  const SamplesCsv r = parseSamplesCsv(text);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.errorLine, 4);
  EXPECT_NE(r.error.find("line 4"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("0.x"), std::string::npos) << r.error;

  const std::string shortLine = csvWithRows(3) + "0.1,2\n";
  const SamplesCsv fields = parseSamplesCsv(shortLine);
  EXPECT_FALSE(fields.ok);
  EXPECT_EQ(fields.errorLine, 5);
  EXPECT_NE(fields.error.find("expected 18 fields, found 2"), std::string::npos) << fields.error;

  std::string backwards = csvWithRows(2) + "0.01";  // t_s earlier than the row before
  for (int f = 1; f < 18; ++f) backwards += ",1";
  backwards += '\n';
  const SamplesCsv order = parseSamplesCsv(backwards);
  EXPECT_FALSE(order.ok);
  EXPECT_EQ(order.errorLine, 4);

  // The clock must be a number: "nan" and "inf" read as doubles but cannot pace a replay (the
  // fuzz target checks this too).
  for (const char* t : {"nan", "inf", "-inf"}) {
    std::string text = csvWithRows(0) + t;
    for (int f = 1; f < 18; ++f) text += ",1";
    text += '\n';
    const SamplesCsv clock = parseSamplesCsv(text);
    EXPECT_FALSE(clock.ok) << t;
    EXPECT_EQ(clock.errorLine, 2) << t;
    EXPECT_NE(clock.error.find("not a finite time"), std::string::npos) << clock.error;
  }

  const SamplesCsv header = parseSamplesCsv("time,x\n1,2\n");
  EXPECT_FALSE(header.ok);
  EXPECT_EQ(header.errorLine, 1);
}

std::string headerWith(const std::vector<std::string>& extra) {
  std::string text;
  for (auto c : kSessionColumns) {
    if (!text.empty()) text += ',';
    text += c;
  }
  for (const std::string& c : extra) {
    text += ',';
    text += c;
  }
  text += '\n';
  return text;
}

std::string rowWith(double tS, const std::vector<std::string>& extra) {
  std::string line = std::to_string(tS);
  for (std::size_t f = 1; f < kSessionColumns.size(); ++f) line += ",0.5";
  for (const std::string& v : extra) {
    line += ',';
    line += v;
  }
  line += '\n';
  return line;
}

// The command columns come as a pair, after the other optional groups; a header with one of the
// two, the pair swapped or out of order is refused at line 1 with the column named, and a field
// in them that is not a number with its line and column, as in every other column.
TEST(SessionRecording, ReaderNamesTheLineAndColumnOfABrokenCommandPair) {
  struct Case {
    std::vector<std::string> columns;
    std::vector<std::string> words;
  };
  const Case cases[] = {
      {{"Xcc_mm"}, {"column 19 (Xcc_mm)", "not followed by Ycc_mm", "Xcc_mm,Ycc_mm"}},
      {{"Ycc_mm"}, {"column 19 (Ycc_mm)", "without Xcc_mm before it"}},
      {{"Ycc_mm", "Xcc_mm"}, {"column 19 (Ycc_mm)", "without Xcc_mm before it"}},
      {{"Xcc_mm", "Ycc_mm", "Xc_model_mm", "Yc_model_mm"},
       {"column 21 (Xc_model_mm)", "out of place", "Xc_model_mm,Yc_model_mm; Xc_true_mm"}},
      {{"Xcc_mm", "Ycc_mm", "Xcc_mm", "Ycc_mm"}, {"column 21 (Xcc_mm)", "out of place"}},
      {{"Xc_model_mm", "Yc_model_mm", "Ycc_mm"}, {"column 21 (Ycc_mm)", "without Xcc_mm"}},
      {{"Xcc_mm", "Ycc_mm", "Zcc_mm"}, {"column 21 (Zcc_mm)", "not a ballcloth samples column"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.columns.size() > 1 ? c.columns[0] + "," + c.columns[1] : c.columns[0]);
    std::vector<std::string> values(c.columns.size(), "1");
    const SamplesCsv r = parseSamplesCsv(headerWith(c.columns) + rowWith(0.02, values));
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.errorLine, 1);
    EXPECT_TRUE(r.rows.empty());
    EXPECT_EQ(r.error.rfind("line 1: ", 0), 0u) << r.error;
    for (const std::string& word : c.words) {
      EXPECT_NE(r.error.find(word), std::string::npos) << word << " in: " << r.error;
    }
  }

  const std::string header = headerWith({"Xcc_mm", "Ycc_mm"});
  const std::string good = rowWith(0.02, {"1.5", "-2"}) + rowWith(0.04, {"1.25", "-2.5"});
  const SamplesCsv fine = parseSamplesCsv(header + good);
  ASSERT_TRUE(fine.ok) << fine.error;
  ASSERT_EQ(fine.rows.size(), 2u);
  ASSERT_TRUE(fine.rows[1].commandMm.has_value());
  EXPECT_EQ(*fine.rows[1].commandMm, Eigen::Vector2d(1.25, -2.5));
  for (const char* bad : {"x", "", "1.5.2", "0x10"}) {
    SCOPED_TRACE(bad);
    const SamplesCsv xcc = parseSamplesCsv(header + good + rowWith(0.06, {bad, "1"}));
    EXPECT_FALSE(xcc.ok);
    EXPECT_EQ(xcc.errorLine, 4);
    EXPECT_NE(xcc.error.find("line 4: column Xcc_mm: "), std::string::npos) << xcc.error;
    const SamplesCsv ycc = parseSamplesCsv(header + good + rowWith(0.06, {"1", bad}));
    EXPECT_FALSE(ycc.ok);
    EXPECT_NE(ycc.error.find("line 4: column Ycc_mm: "), std::string::npos) << ycc.error;
  }
  // A line short of its command fields is a field count error on that line.
  const SamplesCsv shortLine = parseSamplesCsv(header + good + rowWith(0.06, {"1"}));
  EXPECT_FALSE(shortLine.ok);
  EXPECT_NE(shortLine.error.find("line 4: expected 20 fields, found 19"), std::string::npos)
      << shortLine.error;
}

// Sessions recorded before the command columns read as they did: the recorded schema-1 session of
// the test data and every header of the older groups.
TEST(SessionRecording, OlderSessionsWithoutTheCommandColumnsStillRead) {
  const RecordedSession old = readSession(fs::path(BALLCLOTH_SOURCE_DIR) /
                                          "tests/device/recording/data/schema1-cli-simulated");
  ASSERT_TRUE(old.ok) << old.error;
  EXPECT_FALSE(old.samples.hasCommand);
  EXPECT_FALSE(old.samples.rows.empty());
  for (const SessionRow& row : old.samples.rows) EXPECT_FALSE(row.commandMm.has_value());
  std::vector<std::string> model(kSessionModelColumns.begin(), kSessionModelColumns.end());
  std::vector<std::string> all = model;
  all.insert(all.end(), kSessionRawImuColumns.begin(), kSessionRawImuColumns.end());
  for (const auto& columns : {std::vector<std::string>{}, model, all}) {
    SCOPED_TRACE(columns.size());
    const std::vector<std::string> values(columns.size(), "0.25");
    const SamplesCsv r = parseSamplesCsv(headerWith(columns) + rowWith(0.02, values));
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.hasTruth, !columns.empty());
    EXPECT_EQ(r.legacyTruth, !columns.empty());
    EXPECT_EQ(r.hasRawImu, columns.size() == all.size());
    EXPECT_FALSE(r.hasCommand);
    ASSERT_EQ(r.rows.size(), 1u);
    EXPECT_FALSE(r.rows[0].commandMm.has_value());
    // The model's contact point of an older simulated session is its truth, without a pose.
    ASSERT_EQ(r.rows[0].truth.has_value(), !columns.empty());
    if (r.rows[0].truth) {
      EXPECT_EQ(r.rows[0].truth->XcMm, Eigen::Vector2d(0.25, 0.25));
      EXPECT_FALSE(r.rows[0].truth->hasPose);
    }
  }
}

// A simulated plant's truth: nine columns after the base ones, written and read back to the bit;
// a row that had no truth is written as nan and reads back without one, and a truth without the
// ball's pose (from an older session) keeps its contact point and writes nan for the pose.
TEST(SessionRecording, TheTruthColumnsRoundTripAndARowWithoutATruthReadsBackWithout) {
  const fs::path dir = freshDir("truth");
  SessionInfo info;
  info.hasTruth = true;
  SessionWriter w;
  ASSERT_EQ(w.open(dir, info), "");
  std::vector<SessionRow> written;
  for (int i = 0; i < 12; ++i) {
    SessionRow row = makeRow(i);
    if (i == 4) row.truth.reset();
    if (i == 5) row.truth->hasPose = false;
    ASSERT_TRUE(w.append(row));
    written.push_back(row);
  }
  w.close(SessionSummary{});
  const std::string text = slurp(dir / "samples.csv");
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_TRUE(header.ends_with(
      ",Yce_mm,Xc_true_mm,Yc_true_mm,xG_true_mm,yG_true_mm,zG_true_mm,q_true_w,q_true_x,q_true_y,"
      "q_true_z"))
      << header;
  const RecordedSession s = readSession(dir);
  ASSERT_TRUE(s.ok) << s.error;
  ASSERT_TRUE(s.samples.hasTruth);
  EXPECT_FALSE(s.samples.legacyTruth);
  ASSERT_EQ(s.samples.rows.size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    SCOPED_TRACE(i);
    if (i == 5) continue;
    expectSameRow(s.samples.rows[i], written[i]);
  }
  EXPECT_FALSE(s.samples.rows[4].truth.has_value());
  ASSERT_TRUE(s.samples.rows[5].truth.has_value());
  EXPECT_EQ(s.samples.rows[5].truth->XcMm, written[5].truth->XcMm);
  EXPECT_FALSE(s.samples.rows[5].truth->hasPose);
  fs::remove_all(dir);
}

TEST(SessionRecording, ReaderSkipsATornLastLineAndSaysSo) {
  std::string text = csvWithRows(6);
  text += "0.14,0.5,0.5,0.";  // a write cut short
  const SamplesCsv r = parseSamplesCsv(text);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.rows.size(), 6u);
  EXPECT_TRUE(r.tornLastLine);
  EXPECT_NE(r.note.find("line 8"), std::string::npos) << r.note;
  // The same text with its newline is a damaged line, not a torn one.
  EXPECT_FALSE(parseSamplesCsv(text + "\n").ok);
}

TEST(SessionRecording, ReadSessionNamesTheFileAndLine) {
  const fs::path dir = freshDir("damaged");
  SessionWriter w;
  ASSERT_EQ(w.open(dir, SessionInfo{}), "");
  for (int i = 0; i < 3; ++i) w.append(makeRow(i));
  w.close();
  {
    std::ofstream out(dir / "samples.csv", std::ios::app);
    out << "1e9,nonsense\n";
  }
  const RecordedSession s = readSession(dir);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.error.find("samples.csv"), std::string::npos) << s.error;
  EXPECT_NE(s.error.find("line 5"), std::string::npos) << s.error;
  EXPECT_FALSE(readSession(dir / "missing").ok);
  fs::remove_all(dir);
}

TEST(SessionRecording, NewSessionDirDoesNotReuseAFolder) {
  const fs::path parent = freshDir("parent");
  fs::create_directories(parent);
  const fs::path a = newSessionDir(parent);
  fs::create_directories(a);
  const fs::path b = newSessionDir(parent);
  EXPECT_NE(a, b);
  EXPECT_EQ(a.parent_path(), parent);
  fs::remove_all(parent);
}

}  // namespace
}  // namespace ballcloth::device
