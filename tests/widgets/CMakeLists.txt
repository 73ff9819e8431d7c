# Widget tests (label gui). They need a display: run them under Xvfb, e.g.
#   xvfb-run -a -s "-screen 0 1920x1080x24" ctest --test-dir <build> -L gui
# The test main creates the QApplication, so the suite links gmock without gtest_main.
file(GLOB_RECURSE BALLCLOTH_WIDGETS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT BALLCLOTH_WIDGETS_TEST_SOURCES)
  return()
endif()
file(GLOB_RECURSE BALLCLOTH_WIDGETS_TEST_SUPPORT CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*_support.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*_support.h)
add_executable(ballcloth_widgets_tests
  ${BALLCLOTH_WIDGETS_TEST_SOURCES} ${BALLCLOTH_WIDGETS_TEST_SUPPORT})
target_link_libraries(ballcloth_widgets_tests PRIVATE ballcloth::widgets ballcloth::gui_test_support
  ballcloth::test_support Qt6::Test GTest::gmock)
# The shared test support (csv_read_support.h, ...) sits at this folder's top, above the tests.
target_include_directories(ballcloth_widgets_tests PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(ballcloth_widgets_tests PROPERTIES AUTOMOC ON)
ballcloth_target_defaults(ballcloth_widgets_tests)
gtest_discover_tests(ballcloth_widgets_tests
  DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS gui TIMEOUT ${BALLCLOTH_GUI_TEST_TIMEOUT}
    ENVIRONMENT "${BALLCLOTH_TEST_ENVIRONMENT}")

# Frame-rate figures of the 3-D view and plots fed at 200 Hz (not a test: prints fps and
# frame-time percentiles). Run under Xvfb: xvfb-run -a -s "-screen 0 1920x1080x24" ballcloth-view-bench
add_executable(ballcloth-view-bench view_bench_main.cpp)
target_link_libraries(ballcloth-view-bench PRIVATE ballcloth::widgets)
target_include_directories(ballcloth-view-bench PRIVATE ${PROJECT_SOURCE_DIR})
ballcloth_target_defaults(ballcloth-view-bench)

# Screenshots of the bench set-up pages in a plain QWizard at 1280x800 against the in-process bench
# (not a test). Run under Xvfb: xvfb-run -a -s "-screen 0 1280x800x24" ballcloth-setup-pages-shot DIR [ja]
add_executable(ballcloth-setup-pages-shot setup_pages_shot_main.cpp)
target_link_libraries(ballcloth-setup-pages-shot PRIVATE ballcloth::widgets ballcloth::test_support Qt6::Test)
target_include_directories(ballcloth-setup-pages-shot PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(ballcloth-setup-pages-shot PRIVATE
  BALLCLOTH_QM_DIR="${PROJECT_BINARY_DIR}/app/gui")
ballcloth_target_defaults(ballcloth-setup-pages-shot)
