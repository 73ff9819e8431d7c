# Checks the barrier between a simulated plant's truth and what plans, estimates or controls
# (docs/architecture.md section 3): no file of the model and none of run control's controllers and
# estimators names the truth's types or headers. Run as a script:
#
#   cmake -DSOURCE_DIR=<repo> -P cmake/check_truth_barrier.cmake
#
# The truth (device/simulation/plant_truth.h) travels beside the bench samples from the simulated
# hand (Hand::takeSamplesWithTruth) to the recorder (SessionRow, device/recording/session_row.h),
# the views and the run's truth figures (device/run/truth_figures.*). Controllers and estimators
# take BenchRow / Sample, which cannot carry it. A file of device/run is a controller or estimator
# unless it is named in the list below of those that carry the truth to the record and the figures;
# so a new loop or estimator is checked without anyone remembering to add it. Every violation is
# listed with its file and line; the script fails when there is one.

cmake_minimum_required(VERSION 3.25)

if(NOT SOURCE_DIR)
  message(FATAL_ERROR "check_truth_barrier: pass -DSOURCE_DIR=<repo>")
endif()

# What names the truth: its type, the row that carries it, the hand's call that hands it out, and
# the headers of both.
set(truth_pattern "PlantTruth|SessionRow|takeSamplesWithTruth|plant_truth\\.h|session_row\\.h")

# device/run files that carry the truth on to the record and the figures, by design.
set(carriers
  run_controller    # joins the truth to the samples after the estimator and the loop saw them
  truth_figures     # the plant's truth figures of a run
  run_summary_record
  hand_record
  sweep_measurement # scores a recorded session, truth columns included
  sweep_table
  sweep_session
  sweep_plot)

file(GLOB_RECURSE model_files RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/model/*.h ${SOURCE_DIR}/model/*.cpp)
file(GLOB run_files RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/device/run/*.h ${SOURCE_DIR}/device/run/*.cpp)
set(checked ${model_files})
foreach(file IN LISTS run_files)
  get_filename_component(stem ${file} NAME_WLE)
  if(NOT stem IN_LIST carriers)
    list(APPEND checked ${file})
  endif()
endforeach()

set(violations "")
foreach(file IN LISTS checked)
  file(STRINGS ${SOURCE_DIR}/${file} lines)
  set(n 0)
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    if(line MATCHES "${truth_pattern}")
      list(APPEND violations "${file}:${n}: names the plant's truth (${CMAKE_MATCH_0}); controllers and estimators take BenchRow")
    endif()
  endforeach()
endforeach()

list(LENGTH checked count)
if(violations)
  list(JOIN violations "\n" text)
  message(FATAL_ERROR "check_truth_barrier:\n${text}")
endif()
message(STATUS "check_truth_barrier: ${count} files of the model and run control's controllers and estimators name no truth")
