# device: transports, Dynamixel and WitMotion protocols, hands, recording, safety. No widgets.
file(GLOB_RECURSE BALLCLOTH_DEVICE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ballcloth_add_layer(device
  SOURCES ${BALLCLOTH_DEVICE_SOURCES}
  PUBLIC_DEPS ballcloth::model Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE_DEPS PkgConfig::LIBSERIALPORT
  PRECOMPILE <Eigen/Dense> <nlohmann/json.hpp>)
