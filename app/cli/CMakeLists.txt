# Every subcommand lives in its own *_command.cpp; the library holds all but main() so that the tests
# can run the CLI in-process as well as the built program.
file(GLOB BALLCLOTH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM BALLCLOTH_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
ballcloth_add_layer(cli FOLDERS app/cli
  SOURCES ${BALLCLOTH_CLI_SOURCES}
  PUBLIC_DEPS ballcloth::run ballcloth::hand ballcloth::model ballcloth::app_common CLI11::CLI11
              nlohmann_json::nlohmann_json
  PRECOMPILE <Eigen/Dense> <CLI/CLI.hpp> <nlohmann/json.hpp>)

# The parts of the program loaded on demand (on_demand/on_demand_part.h, docs/architecture.md):
# ballcloth-cli-<name>.so beside the program in the build tree, in ${CMAKE_INSTALL_LIBDIR}/ballcloth
# when installed. Each holds its own copy of the layers' code it needs (--exclude-libs keeps those
# symbols inside it) and exports only its table.
# The layers' static libraries go into shared objects here, so their code is position-independent
# (in the program too, where the linker turns the indirections back into direct calls).
set_property(TARGET ballcloth_model ballcloth_device_common ballcloth_transport ballcloth_dynamixel
             ballcloth_witmotion ballcloth_simulation ballcloth_recording ballcloth_hand ballcloth_run
             PROPERTY POSITION_INDEPENDENT_CODE ON)
file(RELATIVE_PATH BALLCLOTH_CLI_PARTS_DIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBDIR}/ballcloth)
set(BALLCLOTH_CLI_PARTS)
function(ballcloth_cli_part name)
  set(target ballcloth_cli_${name}_part)
  add_library(${target} MODULE on_demand/${name}_part.cpp)
  target_link_libraries(${target} PRIVATE ${ARGN})
  target_link_options(${target} PRIVATE LINKER:--exclude-libs,ALL LINKER:--as-needed
                      LINKER:--no-undefined)
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME ballcloth-cli-${name})
  ballcloth_target_defaults(${target})
  install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/ballcloth)
  set(BALLCLOTH_CLI_PARTS ${BALLCLOTH_CLI_PARTS} ${target} PARENT_SCOPE)
endfunction()
ballcloth_cli_part(fit ballcloth::model)
ballcloth_cli_part(plot ballcloth::run)
ballcloth_cli_part(physics ballcloth::simulation)

# The program defines the parts' functions itself (on_demand/*_on_demand.cpp), so the linker takes
# no object that needs Ceres, PLplot or MuJoCo from the libraries, and --as-needed leaves those libraries
# out of the program's start.
add_executable(ballcloth-cli main.cpp on_demand/on_demand_part.cpp on_demand/fit_on_demand.cpp
               on_demand/plot_on_demand.cpp on_demand/physics_on_demand.cpp)
target_link_libraries(ballcloth-cli PRIVATE ballcloth::cli ${CMAKE_DL_LIBS})
target_link_options(ballcloth-cli PRIVATE LINKER:--as-needed)
target_compile_definitions(ballcloth-cli PRIVATE
  BALLCLOTH_CLI_PARTS_DIR="${BALLCLOTH_CLI_PARTS_DIR}")
add_dependencies(ballcloth-cli ${BALLCLOTH_CLI_PARTS})
ballcloth_target_defaults(ballcloth-cli)
if(BALLCLOTH_PCH)
  target_precompile_headers(ballcloth-cli REUSE_FROM ballcloth_cli)
endif()
install(TARGETS ballcloth-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
