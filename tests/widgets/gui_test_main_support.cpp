// main() of the widget tests: every test needs the one QApplication. No default OpenGL surface
// format is set: the 3-D view renders in VTK's own offscreen window, not in a Qt OpenGL context.
#include <gmock/gmock.h>

#include <QApplication>
#include <chrono>
#include <cstdio>
#include <string>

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
  QApplication app(argc, argv);
  ::testing::InitGoogleMock(&argc, argv);
  return RUN_ALL_TESTS();
}
