# libFuzzer targets, one per wire parser (docs/style.md section 6; QGroundControl's MAVLink fuzzer
# is the model).
# Built only with BALLCLOTH_FUZZ=ON and clang: `cmake --preset fuzz`, then scripts/fuzz.sh.
#
# The parsers are compiled again here into a small instrumented library, so coverage guidance sees
# them and the fuzz build does not depend on the rest of the device layer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BALLCLOTH_FUZZ needs clang (libFuzzer): use `cmake --preset fuzz`")
endif()

set(BALLCLOTH_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
set(device_dir ${PROJECT_SOURCE_DIR}/device)
add_library(ballcloth_fuzz_protocols STATIC
  ${device_dir}/dynamixel/crc.cpp
  ${device_dir}/dynamixel/packet.cpp
  ${device_dir}/dynamixel/packet_parser.cpp
  ${device_dir}/dynamixel/control_table.cpp
  ${device_dir}/dynamixel/fingertip_calibration.cpp
  ${device_dir}/recording/atomic_file.cpp
  ${device_dir}/witmotion/frame.cpp
  ${device_dir}/witmotion/frame_encoder.cpp
  ${device_dir}/witmotion/frame_parser.cpp
  ${device_dir}/recording/session_reader.cpp
  ${device_dir}/recording/session_manifest.cpp
  ${device_dir}/recording/contact_estimate.cpp
  ${device_dir}/recording/session_plan.cpp
  ${device_dir}/hand/imu_correction.cpp
  ${PROJECT_SOURCE_DIR}/model/orientation.cpp
  ${PROJECT_SOURCE_DIR}/model/orbit.cpp)
target_include_directories(ballcloth_fuzz_protocols PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ballcloth_fuzz_protocols PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(ballcloth_fuzz_protocols PRIVATE ${BALLCLOTH_FUZZ_FLAGS})
ballcloth_target_defaults(ballcloth_fuzz_protocols)

set(BALLCLOTH_FUZZ_TARGETS "")
foreach(name dxl_packet_parser witmotion_frame_parser calibration_json session_samples_csv
        session_manifest)
  set(target fuzz_${name})
  add_executable(${target} ${name}_fuzz.cpp)
  target_link_libraries(${target} PRIVATE ballcloth_fuzz_protocols)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  ballcloth_target_defaults(${target})
  list(APPEND BALLCLOTH_FUZZ_TARGETS ${target})
endforeach()
add_custom_target(fuzz DEPENDS ${BALLCLOTH_FUZZ_TARGETS})
