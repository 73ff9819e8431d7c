#include "device/simulation/mujoco_guard.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <string>
#include <thread>

namespace ballcloth::device {
namespace {

void raiseError(void*) { mju_error("the test's error"); }
void raiseWarning(void*) { mju_warning("the test's warning"); }
void countUp(void* context) { ++*static_cast<int*>(context); }

TEST(MujocoGuard, AnErrorComesBackAsTextAndTheProcessGoesOn) {
  const auto error = guardedMujocoCall(&raiseError, nullptr);
  ASSERT_TRUE(error);
  EXPECT_EQ(*error, "the test's error");
  // The guard is ready for the next call, which returns normally.
  int calls = 0;
  EXPECT_FALSE(guardedMujocoCall(&countUp, &calls));
  EXPECT_EQ(calls, 1);
}

TEST(MujocoGuard, WarningsAreKeptForTheThreadThatRaisedThem) {
  installMujocoHandlers();
  (void)takeMujocoWarning();
  EXPECT_FALSE(guardedMujocoCall(&raiseWarning, nullptr));
  std::optional<std::string> otherThread;
  std::thread([&] { otherThread = takeMujocoWarning(); }).join();
  EXPECT_FALSE(otherThread);
  EXPECT_EQ(takeMujocoWarning(), "the test's warning");
  EXPECT_FALSE(takeMujocoWarning()) << "taking a warning clears it";
}

TEST(MujocoGuard, ErrorsOnTwoThreadsStayApart) {
  std::optional<std::string> a;
  std::optional<std::string> b;
  std::thread ta([&] {
    for (int i = 0; i < 100; ++i) a = guardedMujocoCall(&raiseError, nullptr);
  });
  std::thread tb([&] {
    int calls = 0;
    for (int i = 0; i < 100; ++i) b = guardedMujocoCall(&countUp, &calls);
  });
  ta.join();
  tb.join();
  EXPECT_EQ(a, "the test's error");
  EXPECT_FALSE(b);
}

}  // namespace
}  // namespace ballcloth::device
