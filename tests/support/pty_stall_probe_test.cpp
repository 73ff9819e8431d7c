// The pty probe beside a test's bench: it times its own bytes through a pty pair, and explains a
// lost link only when the hold it saw reaches the link's limit.
#include "tests/support/pty_stall_probe.h"

#include <gtest/gtest.h>

#include "tests/support/wait_for.h"

namespace ballcloth::testing {
namespace {

TEST(PtyStallProbe, TimesItsBytesAndExplainsOnlyAHoldAsLongAsTheLimit) {
  const PtyStallProbe probe;
  ASSERT_TRUE(probe.ok()) << probe.error();
  ASSERT_TRUE(waitFor([&] { return probe.probes() >= 5; }, std::chrono::seconds(20)));
  EXPECT_GT(probe.longestDelayS(), 0.0);
  // Whatever the machine did, a limit of zero was reached and one of a day was not.
  const auto zero = probe.explainLoss(0.0);
  ASSERT_TRUE(zero);
  EXPECT_NE(zero->find("the machine held pseudo-terminal bytes for"), std::string::npos) << *zero;
  EXPECT_NE(zero->find("limit of 0 ms"), std::string::npos) << *zero;
  EXPECT_FALSE(probe.explainLoss(86400.0));
}

}  // namespace
}  // namespace ballcloth::testing
