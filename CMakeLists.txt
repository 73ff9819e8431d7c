cmake_minimum_required(VERSION 3.25)
# C is enabled as well: VTK's Debian package needs find_package(MPI COMPONENTS C).
project(ballcloth VERSION 0.1.0 DESCRIPTION "In-hand rolling manipulation of a ball on a cloth"
        LANGUAGES C CXX)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(BALLCLOTH_BUILD_GUI "Build the Qt6/VTK operator GUI (widgets/ and the ballcloth program)" ON)
option(BALLCLOTH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(BALLCLOTH_BUILD_BENCH "Build the Google Benchmark programs (target: bench)" ON)
option(BALLCLOTH_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
set(BALLCLOTH_SANITIZE "" CACHE STRING "Sanitizers for our targets, e.g. address,undefined")

include(BallclothTargets)
include(GNUInstallDirs)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# The physics bench (device/simulation/physics_*): Debian 12's libmujoco-dev, MuJoCo 2.2.2.
find_package(mujoco REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSERIALPORT REQUIRED IMPORTED_TARGET libserialport)
# The sweep's figures (device/run/sweep_plot.*): PNG through the pngcairo driver
# (plplot-driver-cairo), SVG through the svg driver.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)

# Program version and source root for session files and --version.
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/ballcloth_version.h @ONLY)

add_subdirectory(model)
add_subdirectory(device)
if(BALLCLOTH_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets LinguistTools Test)
  # Debian's VTK config refers to MPI::MPI_C; it must exist before VTK is looked up.
  find_package(MPI COMPONENTS C)
  find_package(VTK 9 REQUIRED COMPONENTS
    CommonCore CommonDataModel FiltersSources FiltersCore RenderingCore RenderingOpenGL2
    RenderingFreeType RenderingAnnotation InteractionStyle IOImage)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
# What each layer links, for the include check (cmake/check_layer_includes.cmake, run as a test).
ballcloth_write_layer_table(${PROJECT_BINARY_DIR}/layer_table.cmake)

if(BALLCLOTH_BUILD_TESTS OR BALLCLOTH_BUILD_BENCH OR BALLCLOTH_FUZZ)
  enable_testing()
  add_subdirectory(tests)
endif()

include(BallclothPackaging)
