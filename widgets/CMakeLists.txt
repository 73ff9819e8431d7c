# widgets: reusable Qt widgets of the operator GUI (3-D cloth view, live plots, control panels).
# Depends on device and model only; the main window and wiring live in app/gui.
set(CMAKE_AUTOMOC ON)
file(GLOB BALLCLOTH_WIDGETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ballcloth_add_layer(widgets
  SOURCES ${BALLCLOTH_WIDGETS_SOURCES}
  PUBLIC_DEPS ballcloth::device ballcloth::model Qt6::Widgets Qt6::OpenGLWidgets Qt6::Charts
              ${VTK_LIBRARIES})
set_target_properties(ballcloth_widgets PROPERTIES AUTOMOC ON)
# VTK's object factories (OpenGL2 render window, FreeType text) register through autoinit.
vtk_module_autoinit(TARGETS ballcloth_widgets MODULES ${VTK_LIBRARIES})
