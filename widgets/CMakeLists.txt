# widgets: reusable Qt widgets of the operator GUI (3-D cloth view, live plots, control panels).
# Depends on run, device and model only; the main window and wiring live in app/gui.
set(CMAKE_AUTOMOC ON)
# Folders: view3d/ (the VTK 3-D view), plots/, panels/ (control panels), common/ (shared helpers).
file(GLOB_RECURSE BALLCLOTH_WIDGETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# X11 and GLX: view3d/opengl_probe.cpp asks for an OpenGL context before VTK would abort without.
find_package(X11 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS GLX)
ballcloth_add_layer(widgets
  SOURCES ${BALLCLOTH_WIDGETS_SOURCES}
  PUBLIC_DEPS ballcloth::run ballcloth::device ballcloth::model Qt6::Widgets
              ${VTK_LIBRARIES}
  PRIVATE_DEPS X11::X11 OpenGL::GLX)
set_target_properties(ballcloth_widgets PROPERTIES AUTOMOC ON)
# VTK's object factories (OpenGL2 render window, FreeType text) register through autoinit.
vtk_module_autoinit(TARGETS ballcloth_widgets MODULES ${VTK_LIBRARIES})
