# Tests of cmake/check_layer_includes.cmake: it passes a tree whose includes keep to the layers, and
# fails, naming the file, the line and the header, on each kind of violation.
#
#   cmake -DCHECK=cmake/check_layer_includes.cmake -DWORK_DIR=<scratch dir> -P this file
#
# The layers of the test tree, from the bottom (P: public link, p: private link):
#   low   lib/low          P Eigen3::Eigen, p PkgConfig::LIBSERIALPORT
#   side  lib/side
#   mid   lib/mid          P low, p Ceres::ceres
#   high  app/high         P mid, P Qt6::Widgets
#   inner app/high/inner   p high            (a folder inside another layer's)
#   top   app/top          P inner

cmake_minimum_required(VERSION 3.25)

if(NOT CHECK OR NOT WORK_DIR)
  message(FATAL_ERROR "pass -DCHECK=<check_layer_includes.cmake> -DWORK_DIR=<scratch dir>")
endif()

set(failures "")

function(write_table file)
  cmake_parse_arguments(ARG "CYCLE" "" "" ${ARGN})
  set(low_public "Eigen3::Eigen")
  if(ARG_CYCLE)
    set(low_public "Eigen3::Eigen layer_mid")
  endif()
  file(WRITE ${file} "
set(LAYERS layer_low layer_side layer_mid layer_high layer_inner layer_top)
set(LAYER_layer_low_FOLDERS lib/low)
set(LAYER_layer_low_PUBLIC ${low_public})
set(LAYER_layer_low_PRIVATE PkgConfig::LIBSERIALPORT)
set(LAYER_layer_side_FOLDERS lib/side)
set(LAYER_layer_mid_FOLDERS lib/mid)
set(LAYER_layer_mid_PUBLIC layer_low)
set(LAYER_layer_mid_PRIVATE Ceres::ceres)
set(LAYER_layer_high_FOLDERS app/high)
set(LAYER_layer_high_PUBLIC layer_mid Qt6::Widgets)
set(LAYER_layer_inner_FOLDERS app/high/inner)
set(LAYER_layer_inner_PRIVATE layer_high)
set(LAYER_layer_top_FOLDERS app/top)
set(LAYER_layer_top_PUBLIC layer_inner)
")
endfunction()

# A tree whose every include keeps to its layer.
function(write_clean_tree root)
  file(REMOVE_RECURSE ${root})
  file(WRITE ${root}/lib/low/low.h "#pragma once\n#include <Eigen/Core>\n#include <vector>\n")
  file(WRITE ${root}/lib/low/low.cpp
    "#include \"lib/low/low.h\"\n\n#include <libserialport.h>\n#include \"generated_version.h\"\n")
  file(WRITE ${root}/lib/side/side.h "#pragma once\n")
  file(WRITE ${root}/lib/mid/mid_detail.h "#pragma once\n")
  file(WRITE ${root}/lib/mid/mid.h "#pragma once\n#include \"mid_detail.h\"\n#include \"lib/low/low.h\"\n")
  file(WRITE ${root}/lib/mid/mid.cpp
    "#include \"lib/mid/mid.h\"\n#include <ceres/problem.h>\n#include <Eigen/Dense>\n")
  file(WRITE ${root}/app/high/high.h "#pragma once\n#include <QWidget>\n#include \"lib/mid/mid.h\"\n")
  file(WRITE ${root}/app/high/high.cpp
    "#include \"app/high/high.h\"\n  #  include \"lib/low/low.h\"\n#include <Eigen/Core>\n")
  file(WRITE ${root}/app/high/inner/inner.h "#pragma once\n#include \"app/high/high.h\"\n")
  file(WRITE ${root}/app/high/inner/inner.cpp
    "#include \"app/high/inner/inner.h\"\n#include \"lib/low/low.h\"\n#include <QString>\n")
  file(WRITE ${root}/app/top/top.cpp "#include \"app/high/inner/inner.h\"\n")
  file(WRITE ${root}/tests/support/helper.h "#pragma once\n")
endfunction()

# Runs the check on root with table; expect: PASS, or a regex the failure's output must match.
function(expect_check name root table expect)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${root} -DTABLE=${table} -P ${CHECK}
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  # CMake wraps long messages: compare with the white space folded.
  string(REGEX REPLACE "[ \t\r\n]+" " " output "${out}${err}")
  if(expect STREQUAL "PASS")
    if(NOT result EQUAL 0)
      list(APPEND failures "${name}: expected the check to pass, it failed:\n${output}")
    elseif(NOT output MATCHES "11 files of 6 layers")
      list(APPEND failures "${name}: the check passed without reading the tree:\n${output}")
    endif()
  elseif(result EQUAL 0)
    list(APPEND failures "${name}: expected the check to fail, it passed:\n${output}")
  elseif(NOT output MATCHES "${expect}")
    list(APPEND failures "${name}: the failure does not say '${expect}':\n${output}")
  endif()
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

# One violation added to the clean tree: file (relative) with content, then the expectation.
function(expect_violation name file content expect)
  set(root ${WORK_DIR}/${name})
  write_clean_tree(${root})
  file(WRITE ${root}/${file} "${content}")
  expect_check(${name} ${root} ${WORK_DIR}/table.cmake "${expect}")
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

write_table(${WORK_DIR}/table.cmake)
write_clean_tree(${WORK_DIR}/clean)
expect_check(clean ${WORK_DIR}/clean ${WORK_DIR}/table.cmake PASS)

expect_violation(upward lib/low/bad.cpp "#include <vector>\n\n#include \"lib/mid/mid.h\"\n"
  "lib/low/bad.cpp:3: includes \"lib/mid/mid.h\" of layer_mid, which layer_low does not link")
expect_violation(sideways lib/mid/bad.cpp "#include \"lib/side/side.h\"\n"
  "lib/mid/bad.cpp:1: includes \"lib/side/side.h\" of layer_side, which layer_mid does not link")
expect_violation(private_layer_is_not_passed_on app/top/bad.cpp "#include \"app/high/high.h\"\n"
  "app/top/bad.cpp:1: includes \"app/high/high.h\" of layer_high, which layer_top does not link")
expect_violation(nested_folder_is_its_own_layer app/high/inner/bad.cpp
  "#include \"lib/side/side.h\"\n"
  "app/high/inner/bad.cpp:1: includes \"lib/side/side.h\" of layer_side, which layer_inner")
expect_violation(outside_every_library lib/low/bad.h "#pragma once\n#include \"tests/support/helper.h\"\n"
  "lib/low/bad.h:2: includes \"tests/support/helper.h\", which is in no library")
expect_violation(qt_below_the_widgets lib/mid/bad.cpp "#include <QString>\n"
  "lib/mid/bad.cpp:1: includes <QString>, but layer_mid links nothing that provides it")
expect_violation(private_third_party_is_not_passed_on app/high/bad.cpp
  "#include <Eigen/Core>\n#include <ceres/problem.h>\n"
  "app/high/bad.cpp:2: includes <ceres/problem.h>, but layer_high links nothing")
expect_violation(private_third_party_of_a_dependency app/top/bad.cpp "#include <libserialport.h>\n"
  "app/top/bad.cpp:1: includes <libserialport.h>, but layer_top links nothing")

write_table(${WORK_DIR}/cycle_table.cmake CYCLE)
expect_check(cycle ${WORK_DIR}/clean ${WORK_DIR}/cycle_table.cmake
  "cycle: layer_low -> layer_mid -> layer_low")

if(failures)
  list(JOIN failures "\n\n" text)
  message(FATAL_ERROR "${text}")
endif()
message(STATUS "check_layer_includes: passes the clean tree and fails on each of 9 violations")
