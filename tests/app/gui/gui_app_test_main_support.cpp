// main() of the GUI program's tests: the one QApplication, and an isolated settings and data
// location so no test reads or writes the user's.
#include <gmock/gmock.h>

#include <QApplication>
#include <chrono>
#include <cstdio>
#include <string>
#include <QStandardPaths>

#include "tests/support/display_wait.h"

int main(int argc, char** argv) {
  if (ballcloth::test_support::onlyListsTests(argc, argv)) {
    ::testing::InitGoogleMock(&argc, argv);
    return RUN_ALL_TESTS();
  }
  std::string why;
  if (!ballcloth::test_support::waitForDisplay(std::chrono::seconds(20), &why)) {
    std::fprintf(stderr, "%s\n", why.c_str());
    return 1;
  }
  QStandardPaths::setTestModeEnabled(true);
  QApplication app(argc, argv);
  ::testing::InitGoogleMock(&argc, argv);
  return RUN_ALL_TESTS();
}
