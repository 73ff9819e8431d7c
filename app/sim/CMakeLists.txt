# ballcloth-sim: the bench on pseudo-terminals (two emulated Dynamixel servos and a WitMotion IMU).
# All logic lives in device/emulators/; this program only parses options and wires the parts together.
file(GLOB BALLCLOTH_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT BALLCLOTH_SIM_SOURCES)
  return()
endif()
add_executable(ballcloth-sim ${BALLCLOTH_SIM_SOURCES})
target_link_libraries(ballcloth-sim PRIVATE ballcloth::emulators ballcloth::device_common
  ballcloth::app_common CLI11::CLI11)
ballcloth_target_defaults(ballcloth-sim)
ballcloth_register_layer(ballcloth-sim app/sim)
install(TARGETS ballcloth-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
