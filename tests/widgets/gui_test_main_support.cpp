// main() of the widget tests: the OpenGL surface format VTK needs must be the default before the
// QApplication exists, and every test needs that one application.
#include <gmock/gmock.h>

#include <QApplication>
#include <chrono>
#include <cstdio>
#include <string>

#include "tests/support/display_wait.h"
#include "widgets/view3d/vtk_host.h"

int main(int argc, char** argv) {
  std::string why;
  if (!ballcloth::test_support::waitForDisplay(std::chrono::seconds(20), &why)) {
    std::fprintf(stderr, "%s\n", why.c_str());
    return 1;
  }
  ballcloth::widgets::VtkHost::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  ::testing::InitGoogleMock(&argc, argv);
  return RUN_ALL_TESTS();
}
