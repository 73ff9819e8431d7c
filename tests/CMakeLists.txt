# One GoogleTest executable per layer, tests mirroring the sources (model/x.cpp ->
# tests/model/x_test.cpp). Labels: unit, integration, gui. Discovery runs at test time, so the gui
# suites are listed under the same Xvfb display they run on.
include(GoogleTest)

# A sanitized build (the asan preset: unoptimised, AddressSanitizer and UBSan) runs the models
# several times slower: one 1 ms step of a simulated ball costs about 4 ms of CPU. Its test
# timeouts stretch by this factor, so a timeout still means a hang, not the sanitizer's cost.
if(BALLCLOTH_SANITIZE)
  set(BALLCLOTH_TEST_TIMEOUT_SCALE 8)
else()
  set(BALLCLOTH_TEST_TIMEOUT_SCALE 1)
endif()
math(EXPR BALLCLOTH_GUI_TEST_TIMEOUT "120 * ${BALLCLOTH_TEST_TIMEOUT_SCALE}")
# What every test process (and the ballcloth-cli and ballcloth-sim children it starts) runs with:
# in a sanitized build, LeakSanitizer skips the system libraries' own leaks listed in
# lsan_suppressions.txt.
set(BALLCLOTH_TEST_ENVIRONMENT "")
if(BALLCLOTH_SANITIZE)
  set(BALLCLOTH_TEST_ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_suppressions.txt")
endif()

# ballcloth_add_test_suite(NAME DIR LABEL TIMEOUT DEPS... [RUN_ALONE gtest-filter])
# Tests matching RUN_ALONE run with nothing beside them (they load the machine on purpose, as the
# busy-disk run does, and would starve the timing of whatever ctest -j ran next to them).
function(ballcloth_add_test_suite name dir label timeout)
  cmake_parse_arguments(PARSE_ARGV 4 suite "" "RUN_ALONE" "")
  math(EXPR timeout "${timeout} * ${BALLCLOTH_TEST_TIMEOUT_SCALE}")
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  file(GLOB_RECURSE support CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_support.cpp)
  set(target ballcloth_${name}_tests)
  add_executable(${target} ${srcs} ${support})
  target_link_libraries(${target} PRIVATE ${suite_UNPARSED_ARGUMENTS} GTest::gmock GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    BALLCLOTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BALLCLOTH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  ballcloth_target_defaults(${target})
  ballcloth_precompile(${target} <gtest/gtest.h> <gmock/gmock.h> <Eigen/Dense>)
  if(NOT suite_RUN_ALONE)
    gtest_discover_tests(${target}
      DISCOVERY_MODE PRE_TEST
      PROPERTIES LABELS ${label} TIMEOUT ${timeout} ENVIRONMENT "${BALLCLOTH_TEST_ENVIRONMENT}")
    return()
  endif()
  gtest_discover_tests(${target}
    DISCOVERY_MODE PRE_TEST
    TEST_FILTER "-${suite_RUN_ALONE}"
    PROPERTIES LABELS ${label} TIMEOUT ${timeout} ENVIRONMENT "${BALLCLOTH_TEST_ENVIRONMENT}")
  gtest_discover_tests(${target}
    DISCOVERY_MODE PRE_TEST
    TEST_FILTER "${suite_RUN_ALONE}"
    PROPERTIES LABELS ${label} TIMEOUT ${timeout} RUN_SERIAL TRUE
      ENVIRONMENT "${BALLCLOTH_TEST_ENVIRONMENT}")
endfunction()

# Test support shared by the suites and the benchmarks: the in-memory transport and its kin, and
# the device emulators on in-memory links behind a fault injector. It is not part of any shipped
# library.
file(GLOB BALLCLOTH_TEST_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
list(FILTER BALLCLOTH_TEST_SUPPORT_SOURCES EXCLUDE REGEX "(_test|display_wait)\\.cpp$")
ballcloth_add_layer(test_support
  SOURCES ${BALLCLOTH_TEST_SUPPORT_SOURCES}
  PUBLIC_DEPS ballcloth::emulators ballcloth::device)
if(BALLCLOTH_BUILD_GUI)
  # The GUI suites' mains wait for the X display before their QApplication (display_wait.h).
  pkg_check_modules(XCB REQUIRED IMPORTED_TARGET xcb)
  ballcloth_add_layer(gui_test_support
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/support/display_wait.cpp
    PRIVATE_DEPS PkgConfig::XCB)
endif()

if(BALLCLOTH_BUILD_TESTS)
  find_package(GTest REQUIRED)
  ballcloth_add_test_suite(model model unit 60 ballcloth::model Ceres::ceres)
  ballcloth_add_test_suite(support support unit 60 ballcloth::test_support)
  # The paths and sections the docs and comments name, against the source tree. It tests no library;
  # Eigen only for the suites' shared precompiled header.
  ballcloth_add_test_suite(docs docs unit 60 Eigen3::Eigen)
  ballcloth_add_test_suite(device device unit 60
    ballcloth::run ballcloth::emulators ballcloth::device ballcloth::test_support)
  ballcloth_add_test_suite(app_common app/common unit 60 ballcloth::app_common)
  ballcloth_add_test_suite(cli app/cli integration 120 ballcloth::cli ballcloth::emulators
    ballcloth::test_support)
  if(TARGET ballcloth_cli_tests)
    target_compile_definitions(ballcloth_cli_tests PRIVATE
      BALLCLOTH_CLI_PATH="$<TARGET_FILE:ballcloth-cli>")
    add_dependencies(ballcloth_cli_tests ballcloth-cli)
  endif()
  ballcloth_add_test_suite(integration integration integration 180
    ballcloth::emulators ballcloth::device ballcloth::cli ballcloth::test_support
    RUN_ALONE CliOnBallclothSim.ASpinSurvivesABusyDisk)
  if(TARGET ballcloth_integration_tests)
    target_compile_definitions(ballcloth_integration_tests PRIVATE
      BALLCLOTH_SIM_PATH="$<TARGET_FILE:ballcloth-sim>"
      BALLCLOTH_CLI_PATH="$<TARGET_FILE:ballcloth-cli>")
    add_dependencies(ballcloth_integration_tests ballcloth-sim ballcloth-cli)
  endif()
  if(BALLCLOTH_BUILD_GUI)
    foreach(gui_dir widgets app/gui)
      if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${gui_dir}/CMakeLists.txt)
        add_subdirectory(${gui_dir})
      endif()
    endforeach()
  endif()
endif()

if(BALLCLOTH_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(BALLCLOTH_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
