// main() of the GUI program's tests: the surface format VTK needs before the one QApplication, and
// an isolated settings and data location so no test reads or writes the user's.
#include <gmock/gmock.h>

#include <QApplication>
#include <QStandardPaths>

#include "widgets/vtk_host.h"

int main(int argc, char** argv) {
  QStandardPaths::setTestModeEnabled(true);
  ballcloth::widgets::VtkHost::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  ::testing::InitGoogleMock(&argc, argv);
  return RUN_ALL_TESTS();
}
