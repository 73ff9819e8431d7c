# Tests of the GUI program (label gui): the real MainWindow, HandController and LiveModel on the
# simulated hand and on recorded sessions, under Xvfb:
#   xvfb-run -a -s "-screen 0 1920x1080x24" ctest --test-dir <build> -L gui
# The test main creates the QApplication after setting the OpenGL surface format VTK needs.
file(GLOB BALLCLOTH_GUI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT BALLCLOTH_GUI_TEST_SOURCES OR NOT TARGET ballcloth_gui)
  return()
endif()
file(GLOB BALLCLOTH_GUI_TEST_SUPPORT CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*_support.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*_support.h)
add_executable(ballcloth_gui_tests ${BALLCLOTH_GUI_TEST_SOURCES} ${BALLCLOTH_GUI_TEST_SUPPORT})
target_link_libraries(ballcloth_gui_tests PRIVATE ballcloth::gui ballcloth::gui_test_support
  ballcloth::test_support Qt6::Test GTest::gmock)
target_include_directories(ballcloth_gui_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(ballcloth_gui_tests PRIVATE BALLCLOTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(ballcloth_gui_tests PROPERTIES AUTOMOC ON)
ballcloth_target_defaults(ballcloth_gui_tests)
gtest_discover_tests(ballcloth_gui_tests
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS gui TIMEOUT ${BALLCLOTH_GUI_TEST_TIMEOUT}
    ENVIRONMENT "${BALLCLOTH_TEST_ENVIRONMENT}")

# Screenshots of the simulated-bench editor and of identification in the main window (not a test).
# Run under Xvfb: xvfb-run -a -s "-screen 0 1280x800x24" ballcloth-identification-shots DIR [ja]
add_executable(ballcloth-identification-shots identification_shots_main.cpp
  recorded_session_support.cpp)
target_link_libraries(ballcloth-identification-shots PRIVATE ballcloth::gui Qt6::Test GTest::gtest)
target_include_directories(ballcloth-identification-shots PRIVATE ${PROJECT_SOURCE_DIR})
ballcloth_target_defaults(ballcloth-identification-shots)

# sweep_service_test.cpp runs the built ballcloth-cli, as the Experiments tab does.
if(TARGET ballcloth-cli)
  target_compile_definitions(ballcloth_gui_tests PRIVATE
    BALLCLOTH_CLI_PATH="$<TARGET_FILE:ballcloth-cli>")
  add_dependencies(ballcloth_gui_tests ballcloth-cli)
endif()

# main_test.cpp runs the built ballcloth without a display, on Qt's offscreen platform.
if(TARGET ballcloth)
  target_compile_definitions(ballcloth_gui_tests PRIVATE
    BALLCLOTH_GUI_PATH="$<TARGET_FILE:ballcloth>")
  add_dependencies(ballcloth_gui_tests ballcloth)
endif()
