// main() of the widget tests: the OpenGL surface format VTK needs must be the default before the
// QApplication exists, and every test needs that one application.
#include <gmock/gmock.h>

#include <QApplication>

#include "widgets/vtk_host.h"

int main(int argc, char** argv) {
  ballcloth::widgets::VtkHost::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  ::testing::InitGoogleMock(&argc, argv);
  return RUN_ALL_TESTS();
}
