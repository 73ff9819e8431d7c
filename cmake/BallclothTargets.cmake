# Per-target defaults for our own code. Nothing here edits global flags: each of our targets opts
# in through ballcloth_target_defaults(), so third-party code keeps its own settings.

function(ballcloth_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  endif()
  if(BALLCLOTH_SANITIZE)
    # No recovery: a sanitizer report aborts the process, so the test that met it fails.
    target_compile_options(${target} PRIVATE -fsanitize=${BALLCLOTH_SANITIZE} -fno-omit-frame-pointer
      -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${BALLCLOTH_SANITIZE})
    # GCC 12's -Wmaybe-uninitialized misfires on the sanitizers' instrumented code (in libstdc++'s
    # std::regex behind gmock's matchers, at -O1); the sanitizers themselves catch the real thing.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
  endif()
endfunction()

# ballcloth_add_layer(NAME SOURCES... DEPENDS...): one static library per layer, headers included
# as "layer/file.h" from the source root.
function(ballcloth_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS;PRECOMPILE" ${ARGN})
  add_library(ballcloth_${name} STATIC ${ARG_SOURCES})
  add_library(ballcloth::${name} ALIAS ballcloth_${name})
  target_include_directories(ballcloth_${name} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  target_link_libraries(ballcloth_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  ballcloth_target_defaults(ballcloth_${name})
  ballcloth_precompile(ballcloth_${name} ${ARG_PRECOMPILE})
endfunction()

# Heavy header-only libraries (Eigen, CLI11, nlohmann-json, GoogleTest) dominate our compile times
# on a 2-core machine; a precompiled header per target parses them once. Off with
# -DBALLCLOTH_PCH=OFF, e.g. to check that every file includes what it uses.
option(BALLCLOTH_PCH "Precompile the heavy third-party headers of our targets" ON)
function(ballcloth_precompile target)
  if(BALLCLOTH_PCH AND ARGN)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()
