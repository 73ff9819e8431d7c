# device: three libraries, each above the one before it.
#  - ballcloth_device: the drivers (transports, Dynamixel and WitMotion protocols, hands, recording,
#    safety) and the in-process simulation the simulated hand runs. No widgets, no run control.
#  - ballcloth_run (run/): run control (plan + hand + recorder + evaluator) above the drivers, so
#    that no driver sees it.
#  - ballcloth_emulators (emulators/): the Dynamixel and WitMotion device emulators on
#    pseudo-terminals that ballcloth-sim and the tests use; nothing that ships as a hand needs them.
set(BALLCLOTH_DEVICE_SOURCES)
foreach(dir common transport dynamixel witmotion hand recording simulation)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  list(APPEND BALLCLOTH_DEVICE_SOURCES ${srcs})
endforeach()
ballcloth_add_layer(device
  SOURCES ${BALLCLOTH_DEVICE_SOURCES}
  PUBLIC_DEPS ballcloth::model Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE_DEPS PkgConfig::LIBSERIALPORT
  PRECOMPILE <Eigen/Dense> <nlohmann/json.hpp>)

file(GLOB BALLCLOTH_RUN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/run/*.cpp)
ballcloth_add_layer(run
  SOURCES ${BALLCLOTH_RUN_SOURCES}
  PUBLIC_DEPS ballcloth::device ballcloth::model
  PRIVATE_DEPS PkgConfig::PLPLOT
  PRECOMPILE <Eigen/Dense> <nlohmann/json.hpp>)

file(GLOB BALLCLOTH_EMULATORS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/emulators/*.cpp)
ballcloth_add_layer(emulators
  SOURCES ${BALLCLOTH_EMULATORS_SOURCES}
  PUBLIC_DEPS ballcloth::device ballcloth::model
  PRECOMPILE <Eigen/Dense>)
