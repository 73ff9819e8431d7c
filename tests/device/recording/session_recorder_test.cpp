#include "device/recording/session_recorder.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <thread>

#include "device/recording/session_reader.h"
#include "tests/device/recording/dev_full_support.h"
#include "tests/device/recording/session_rows_support.h"

namespace ballcloth::device {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// Waits (up to timeout) for done(); the writer thread works on its own clock.
bool eventually(const std::function<bool()>& done, std::chrono::milliseconds timeout = 3000ms) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

SessionSummary summaryOf(long samples, const std::string& error = {}) {
  SessionSummary s;
  s.samples = samples;
  s.error = error;
  return s;
}

SessionInfo modelInfo() {
  SessionInfo info;
  info.hasTruth = true;
  info.plan = SessionPlan{};
  return info;
}

// Rows appended in polls of 4, while the thread writes on its 10 ms clock, come back all and in
// order, exactly.
TEST(SessionRecorder, RowsArriveInOrderAndComplete) {
  const fs::path dir = freshTestDir("recorder-order");
  SessionRecorder r;
  r.setFlushIntervalS(0.01);
  ASSERT_EQ(r.open(dir, modelInfo()), "");
  EXPECT_TRUE(r.isOpen());
  constexpr int kRows = 3000;
  for (int i = 0; i < kRows; ++i) {
    r.append(makeTestRow(i));
    if (i % 4 == 3) std::this_thread::sleep_for(50us);  // a poll's worth, then the UI's other work
  }
  EXPECT_EQ(r.rowsAppended(), kRows);
  EXPECT_EQ(r.close(summaryOf(kRows)), "");
  EXPECT_FALSE(r.isOpen());
  EXPECT_EQ(r.rowsDurable(), kRows);

  const RecordedSession s = readSession(dir);
  ASSERT_TRUE(s.ok) << s.error;
  ASSERT_EQ(s.samples.rows.size(), static_cast<std::size_t>(kRows));
  for (int i = 0; i < kRows; ++i) {
    SCOPED_TRACE(i);
    expectSameRow(s.samples.rows[i], makeTestRow(i));
  }
  ASSERT_TRUE(s.manifest.rows && s.manifest.summary && s.manifest.plan);
  EXPECT_EQ(*s.manifest.rows, kRows);
  EXPECT_EQ(s.manifest.summary->samples, kRows);
  EXPECT_EQ(s.manifest.plan->plan.kind, PlanKind::kSpin);
  fs::remove_all(dir);
}

// With a flush interval far beyond the test the thread has not written the rows yet: close() must
// write every queued row before session.json.
TEST(SessionRecorder, CloseWritesTheRowsStillQueued) {
  const fs::path dir = freshTestDir("recorder-close");
  SessionRecorder r;
  r.setFlushIntervalS(600.0);
  ASSERT_EQ(r.open(dir, modelInfo()), "");
  for (int i = 0; i < 700; ++i) r.append(makeTestRow(i));
  const SamplesCsv before = parseSamplesCsv(slurp(dir / "samples.csv"));
  ASSERT_TRUE(before.ok) << before.error;
  EXPECT_EQ(before.rows.size(), 0u) << "the rows were still queued (the premise of this test)";
  EXPECT_EQ(r.close(summaryOf(700)), "");

  const RecordedSession s = readSession(dir);
  ASSERT_TRUE(s.ok) << s.error;
  ASSERT_EQ(s.samples.rows.size(), 700u);
  expectSameRow(s.samples.rows.back(), makeTestRow(699));
  ASSERT_TRUE(s.manifest.rows && s.manifest.summary);
  EXPECT_EQ(*s.manifest.rows, 700);
  EXPECT_EQ(s.manifest.summary->samples, 700);
  EXPECT_TRUE(s.manifest.endTime.has_value());
  fs::remove_all(dir);
}

// The crash guarantee: rows reach the file within a flush interval while the session stays open,
// without the caller doing anything but append().
TEST(SessionRecorder, RowsReachTheDiskWhileOpen) {
  const fs::path dir = freshTestDir("recorder-open");
  SessionRecorder r;  // default interval, 0.5 s
  ASSERT_EQ(r.open(dir, SessionInfo{}), "");
  for (int i = 0; i < 25; ++i) r.append(makeTestRow(i));
  EXPECT_TRUE(eventually([&] { return r.rowsDurable() == 25; }, 1500ms)) << r.rowsDurable();
  const SamplesCsv onDisk = parseSamplesCsv(slurp(dir / "samples.csv"));
  ASSERT_TRUE(onDisk.ok) << onDisk.error;
  EXPECT_EQ(onDisk.rows.size(), 25u);
  EXPECT_FALSE(onDisk.tornLastLine);
  EXPECT_EQ(r.close(), "");
  fs::remove_all(dir);
}

// A full disk mid-run: the caller hears of it with the cause and how much is safe; the rows that
// reached the disk before stay intact, later rows are dropped, and session.json says how many the
// file holds.
TEST(SessionRecorder, AWriteErrorReachesTheCallerAndKeepsWhatWasWritten) {
  const fs::path dir = freshTestDir("recorder-full");
  SessionRecorder r;
  r.setFlushIntervalS(0.01);
  ASSERT_EQ(r.open(dir, modelInfo()), "");
  for (int i = 0; i < 40; ++i) r.append(makeTestRow(i));
  ASSERT_TRUE(eventually([&] { return r.rowsDurable() == 40; }));
  ASSERT_EQ(redirectOpenFileToDevFull(dir / "samples.csv"), "");
  EXPECT_EQ(r.error(), "");
  for (int i = 40; i < 100; ++i) r.append(makeTestRow(i));
  ASSERT_TRUE(eventually([&] { return !r.error().empty(); })) << "no error after the disk filled";
  const std::string error = r.error();
  EXPECT_NE(error.find("samples.csv"), std::string::npos) << error;
  EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
  EXPECT_NE(error.find("the first 40 rows are on the disk"), std::string::npos) << error;
  const long appended = r.rowsAppended();
  r.append(makeTestRow(100));
  EXPECT_EQ(r.rowsAppended(), appended) << "rows after the error are dropped";
  EXPECT_EQ(r.close(summaryOf(40, "disk full")), error);

  const RecordedSession s = readSession(dir);
  ASSERT_TRUE(s.ok) << s.error;
  ASSERT_EQ(s.samples.rows.size(), 40u);
  for (int i = 0; i < 40; ++i) expectSameRow(s.samples.rows[i], makeTestRow(i));
  ASSERT_TRUE(s.manifest.rows && s.manifest.summary);
  EXPECT_EQ(*s.manifest.rows, 40);
  EXPECT_EQ(s.manifest.summary->error, "disk full");
  fs::remove_all(dir);
}

// The folder removed under a running session: the CSV's open descriptor keeps working (Linux), but
// session.json cannot be written at close; close() says so.
TEST(SessionRecorder, ARemovedFolderIsReportedAtClose) {
  const fs::path dir = freshTestDir("recorder-removed");
  SessionRecorder r;
  r.setFlushIntervalS(0.01);
  ASSERT_EQ(r.open(dir, SessionInfo{}), "");
  for (int i = 0; i < 10; ++i) r.append(makeTestRow(i));
  fs::remove_all(dir);
  const std::string error = r.close();
  EXPECT_NE(error.find("session.json"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(dir)) << "closing must not bring the folder back";
}

TEST(SessionRecorder, OpenErrorsAreReturnedAndNothingRuns) {
  const fs::path dir = freshTestDir("recorder-twice");
  SessionRecorder a;
  ASSERT_EQ(a.open(dir, SessionInfo{}), "");
  SessionRecorder b;
  EXPECT_NE(b.open(dir, SessionInfo{}).find("already holds a recording"), std::string::npos);
  EXPECT_FALSE(b.isOpen());
  b.append(makeTestRow(0));
  EXPECT_EQ(b.rowsAppended(), 0);
  EXPECT_EQ(b.close(), "");
  EXPECT_EQ(a.close(), "");

  SessionRecorder c;
  const std::string e = c.open("/proc/ballcloth-cannot-exist/session", SessionInfo{});
  EXPECT_NE(e.find("cannot create the session folder"), std::string::npos) << e;
  EXPECT_FALSE(c.isOpen());
  fs::remove_all(dir);
}

// One recorder, two sessions one after the other (the GUI records run after run).
TEST(SessionRecorder, ReopensForTheNextSession) {
  const fs::path first = freshTestDir("recorder-first");
  const fs::path second = freshTestDir("recorder-second");
  SessionRecorder r;
  r.setFlushIntervalS(0.01);
  ASSERT_EQ(r.open(first, SessionInfo{}), "");
  for (int i = 0; i < 5; ++i) r.append(makeTestRow(i));
  ASSERT_EQ(r.open(second, SessionInfo{}), "") << "open() closes the session before";
  for (int i = 0; i < 3; ++i) r.append(makeTestRow(i));
  EXPECT_EQ(r.rowsAppended(), 3);
  EXPECT_EQ(r.close(), "");
  EXPECT_EQ(readSession(first).samples.rows.size(), 5u);
  EXPECT_EQ(readSession(second).samples.rows.size(), 3u);
  fs::remove_all(first);
  fs::remove_all(second);
}

}  // namespace
}  // namespace ballcloth::device
