# Tests of cmake/check_truth_barrier.cmake: it passes a tree whose controllers name no truth, and
# fails, naming the file and the line, when a controller or a model file does; a carrier may.
#
#   cmake -DCHECK=cmake/check_truth_barrier.cmake -DWORK_DIR=<scratch dir> -P this file

cmake_minimum_required(VERSION 3.25)

if(NOT CHECK OR NOT WORK_DIR)
  message(FATAL_ERROR "pass -DCHECK=<check_truth_barrier.cmake> -DWORK_DIR=<scratch dir>")
endif()

set(failures "")

# Writes a tree with one clean controller, a carrier that names the truth, and `extra` (file=text).
function(make_tree dir extra_file extra_text)
  file(REMOVE_RECURSE ${dir})
  file(WRITE ${dir}/model/orbit.h "#pragma once\nstruct Orbit {};\n")
  file(WRITE ${dir}/device/run/spin_rate_loop.cpp "#include \"device/recording/bench_row.h\"\n")
  file(WRITE ${dir}/device/run/run_controller.cpp "#include \"device/recording/session_row.h\"\nPlantTruth t;\n")
  if(extra_file)
    file(WRITE ${dir}/${extra_file} "${extra_text}")
  endif()
endfunction()

function(run_check dir out_result out_output)
  execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${dir} -P ${CHECK}
    RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  set(${out_result} ${result} PARENT_SCOPE)
  set(${out_output} "${output}" PARENT_SCOPE)
endfunction()

make_tree(${WORK_DIR}/clean "" "")
run_check(${WORK_DIR}/clean result output)
if(NOT result EQUAL 0)
  list(APPEND failures "a clean tree (a carrier naming the truth) failed:\n${output}")
endif()

foreach(case
    "device/run/orbit_learning_loop.cpp|int a\\n#include \"device/simulation/plant_truth.h\"\\n|device/run/orbit_learning_loop.cpp:2"
    "device/run/new_estimator.h|void add(const SessionRow& r)\\n|device/run/new_estimator.h:1"
    "device/run/feedback_loop.cpp|\\n\\n  hand.takeSamplesWithTruth()\\n|device/run/feedback_loop.cpp:3"
    "model/dead_reckoning.cpp|// PlantTruth\\n|model/dead_reckoning.cpp:1")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 file)
  list(GET parts 1 text)
  list(GET parts 2 where)
  string(REPLACE "\\n" "\n" text "${text}")
  make_tree(${WORK_DIR}/bad "${file}" "${text}")
  run_check(${WORK_DIR}/bad result output)
  if(result EQUAL 0)
    list(APPEND failures "${file} naming the truth passed")
  elseif(NOT output MATCHES "${where}")
    list(APPEND failures "${file}: the message does not name ${where}:\n${output}")
  endif()
endforeach()

if(failures)
  list(JOIN failures "\n" text)
  message(FATAL_ERROR "${text}")
endif()
