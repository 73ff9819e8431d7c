#include "app/cli/child_process_pool.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <map>
#include <string>

namespace ballcloth::cli {
namespace {

ChildJob shell(const std::string& script) { return {{"/bin/sh", "-c", script}}; }

TEST(ChildProcessPool, CollectsEachChildsOutputAndStatus) {
  const std::vector<ChildJob> jobs = {shell("echo one"), shell("echo two >&2; exit 3"),
                                      shell("head -c 200000 /dev/zero | tr '\\0' x")};
  std::map<std::size_t, ChildResult> results;
  runChildProcesses(jobs, 2, [&](std::size_t i, const ChildResult& r) {
    results[i] = r;
    return true;
  });
  ASSERT_EQ(results.size(), 3U);
  EXPECT_TRUE(results[0].succeeded());
  EXPECT_EQ(results[0].out, "one\n");
  EXPECT_FALSE(results[1].succeeded());
  EXPECT_EQ(results[1].exitStatus, 3);
  EXPECT_EQ(results[1].err, "two\n");
  // More than a pipe holds: read while the child writes, never a deadlock.
  EXPECT_EQ(results[2].out.size(), 200000U);
}

// A false from the callback stops the pool: later jobs never start, running ones are ended.
TEST(ChildProcessPool, AFailureStopsTheRestAndKillsTheRunningChildren) {
  const std::vector<ChildJob> jobs = {shell("exit 1"), shell("exec sleep 30"), shell("echo never")};
  std::vector<std::size_t> reported;
  runChildProcesses(jobs, 2, [&](std::size_t i, const ChildResult& r) {
    reported.push_back(i);
    return r.succeeded();
  });
  ASSERT_EQ(reported.size(), 1U);
  EXPECT_EQ(reported[0], 0U);
}

TEST(ChildProcessPool, AProgramThatCannotStartIsReportedNotThrown) {
  std::string error;
  runChildProcesses({{{"/nonexistent/program"}}}, 1, [&](std::size_t, const ChildResult& r) {
    EXPECT_FALSE(r.spawned);
    error = r.err;
    return false;
  });
  EXPECT_NE(error.find("/nonexistent/program"), std::string::npos) << error;
}

TEST(ChildProcessPool, NeverRunsMoreThanParallelAtOnce) {
  // Each child holds a lock file while it runs; a second holder at the same time would fail.
  const std::string lock = "/tmp/ballcloth-pool-" + std::to_string(::getpid());
  const std::string script =
      "mkdir " + lock + " 2>/dev/null || exit 9; sleep 0.05; rmdir " + lock;
  std::vector<ChildJob> jobs(4, shell(script));
  int ok = 0;
  runChildProcesses(jobs, 1, [&](std::size_t, const ChildResult& r) {
    ok += r.succeeded() ? 1 : 0;
    return true;
  });
  EXPECT_EQ(ok, 4);
}

}  // namespace
}  // namespace ballcloth::cli
