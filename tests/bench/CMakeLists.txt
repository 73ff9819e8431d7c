# Google Benchmark programs. `cmake --build <dir> --target bench` builds and runs them and prints
# the figures (docs/model.md section 3.7, docs/architecture.md section 4).
find_package(benchmark REQUIRED)
file(GLOB BALLCLOTH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(NOT BALLCLOTH_BENCH_SOURCES)
  return()
endif()
add_executable(ballcloth-bench ${BALLCLOTH_BENCH_SOURCES})
target_link_libraries(ballcloth-bench PRIVATE ballcloth::cli ballcloth::model ballcloth::run ballcloth::emulators ballcloth::hand ballcloth::test_support benchmark::benchmark_main)
ballcloth_target_defaults(ballcloth-bench)
# sweep_bench.cpp times the built ballcloth-cli, which spawns itself for every run.
target_compile_definitions(ballcloth-bench PRIVATE BALLCLOTH_CLI_PATH="$<TARGET_FILE:ballcloth-cli>")
add_dependencies(ballcloth-bench ballcloth-cli)
add_custom_target(bench
  COMMAND ballcloth-bench --benchmark_counters_tabular=true
  DEPENDS ballcloth-bench
  USES_TERMINAL
  COMMENT "Running ballcloth benchmarks")
