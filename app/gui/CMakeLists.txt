# The operator GUI `ballcloth`. Everything except main() lives in the static library ballcloth_gui,
# so the GUI tests drive the real MainWindow in-process.
if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  return()  # the program's sources are still being written
endif()

file(GLOB BALLCLOTH_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM BALLCLOTH_GUI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/gui_options.cpp)
file(GLOB BALLCLOTH_GUI_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

# The command line is plain C++ (parsed before the QApplication exists): its own library, so the
# test of every program's numeric options (tests/app/common) links it without Qt. Its file sits in
# app/gui, whose include rules it keeps.
ballcloth_add_layer(gui_options
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/gui_options.cpp
  PUBLIC_DEPS ballcloth::app_common ballcloth::recording
  PRIVATE_DEPS CLI11::CLI11)

ballcloth_add_layer(gui FOLDERS app/gui
  SOURCES ${BALLCLOTH_GUI_SOURCES} ${BALLCLOTH_GUI_HEADERS}
  PUBLIC_DEPS ballcloth::gui_options ballcloth::app_common ballcloth::widgets ballcloth::run
              ballcloth::hand ballcloth::model
              Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
  PRIVATE_DEPS CLI11::CLI11)
set_target_properties(ballcloth_gui PROPERTIES AUTOMOC ON)

# Translations, embedded as resources under /i18n. In a static library Qt puts them in an object
# library that travels with the target, so they reach the program and the tests without
# Q_INIT_RESOURCE. The .ts sources live in
# translations/ (refresh them from the code with translations/update_ts.sh).
file(GLOB BALLCLOTH_TS_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/translations/*.ts)
qt_add_lrelease(ballcloth_gui TS_FILES ${BALLCLOTH_TS_FILES} QM_FILES_OUTPUT_VARIABLE BALLCLOTH_QM_FILES)
qt_add_resources(ballcloth_gui ballcloth_translations
  PREFIX /i18n
  BASE ${CMAKE_CURRENT_BINARY_DIR}
  FILES ${BALLCLOTH_QM_FILES})

# The icon (resources/ballcloth.qrc) is compiled into the program itself.
add_executable(ballcloth main.cpp ${PROJECT_SOURCE_DIR}/resources/ballcloth.qrc)
target_link_libraries(ballcloth PRIVATE ballcloth::gui)
set_target_properties(ballcloth PROPERTIES AUTOMOC ON AUTORCC ON)
ballcloth_target_defaults(ballcloth)

install(TARGETS ballcloth RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${BALLCLOTH_QM_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/ballcloth/translations)
install(FILES ${PROJECT_SOURCE_DIR}/resources/ballcloth.svg
  DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${PROJECT_SOURCE_DIR}/resources/ballcloth.desktop
  DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
