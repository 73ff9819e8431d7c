# libFuzzer targets, one per wire parser (docs/style.md section 6; QGroundControl's MAVLink fuzzer
# is the model).
# Built only with BALLCLOTH_FUZZ=ON and clang: `cmake --preset fuzz`, then scripts/fuzz.sh (which
# scripts/test.sh runs for a few seconds per target).
#
# Each target links the layer that holds its parser, as the programs do, so a parser that comes to
# need more of its layer (or of the layers below) still links. In this configuration every library
# of ours is built with libFuzzer's coverage and AddressSanitizer + UBSan
# (ballcloth_target_defaults()), so coverage guidance sees the parsers and what they call.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BALLCLOTH_FUZZ needs clang (libFuzzer): use `cmake --preset fuzz`")
endif()

# target name (fuzz_<name>, from <name>_fuzz.cpp) = the layer it links
set(BALLCLOTH_FUZZ_LAYERS
  dxl_packet_parser=dynamixel
  calibration_json=dynamixel
  witmotion_frame_parser=witmotion
  session_samples_csv=recording
  session_manifest=recording)

set(BALLCLOTH_FUZZ_TARGETS "")
foreach(entry IN LISTS BALLCLOTH_FUZZ_LAYERS)
  string(REPLACE "=" ";" pair ${entry})
  list(GET pair 0 name)
  list(GET pair 1 layer)
  set(target fuzz_${name})
  add_executable(${target} ${name}_fuzz.cpp)
  target_link_libraries(${target} PRIVATE ballcloth::${layer})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  ballcloth_target_defaults(${target})
  list(APPEND BALLCLOTH_FUZZ_TARGETS ${target})
endforeach()
add_custom_target(fuzz DEPENDS ${BALLCLOTH_FUZZ_TARGETS})

# Every <name>_fuzz.cpp has a target: a new fuzzer without one would be built by nothing.
file(GLOB BALLCLOTH_FUZZ_SOURCES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(source IN LISTS BALLCLOTH_FUZZ_SOURCES)
  string(REGEX REPLACE "_fuzz\\.cpp$" "" name ${source})
  if(NOT TARGET fuzz_${name})
    message(FATAL_ERROR "tests/fuzz/${source} has no target: add ${name}=<layer> to BALLCLOTH_FUZZ_LAYERS")
  endif()
endforeach()
