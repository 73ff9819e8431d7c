# ballcloth-sim: the bench on pseudo-terminals (two emulated Dynamixel servos and a WitMotion IMU).
# All logic lives in device/emulators/; this program only parses options and wires the parts together.
# The command line is the library ballcloth_sim, so that the tests walk its options.
if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  return()
endif()
ballcloth_add_layer(sim FOLDERS app/sim
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sim_command_line.cpp
  PUBLIC_DEPS ballcloth::emulators ballcloth::device_common ballcloth::app_common CLI11::CLI11)
add_executable(ballcloth-sim main.cpp)
target_link_libraries(ballcloth-sim PRIVATE ballcloth::sim)
ballcloth_target_defaults(ballcloth-sim)
install(TARGETS ballcloth-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
