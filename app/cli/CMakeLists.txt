# Every subcommand lives in its own *_command.cpp; the library holds all but main() so that the tests
# can run the CLI in-process as well as the built program.
file(GLOB BALLCLOTH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM BALLCLOTH_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
ballcloth_add_layer(cli FOLDERS app/cli
  SOURCES ${BALLCLOTH_CLI_SOURCES}
  PUBLIC_DEPS ballcloth::run ballcloth::hand ballcloth::model ballcloth::app_common CLI11::CLI11
              nlohmann_json::nlohmann_json
  PRECOMPILE <Eigen/Dense> <CLI/CLI.hpp> <nlohmann/json.hpp>)

add_executable(ballcloth-cli main.cpp)
target_link_libraries(ballcloth-cli PRIVATE ballcloth::cli)
ballcloth_target_defaults(ballcloth-cli)
if(BALLCLOTH_PCH)
  target_precompile_headers(ballcloth-cli REUSE_FROM ballcloth_cli)
endif()
install(TARGETS ballcloth-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
