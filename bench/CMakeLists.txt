# Google Benchmark targets; rows go to docs/benchmarks.md. Not part of the test suite: speed is
# measured here and written down, never asserted.
find_package(benchmark REQUIRED)
add_executable(planner_bench planner_bench.cpp)
target_include_directories(planner_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner)
target_link_libraries(planner_bench PRIVATE bs::planner benchmark::benchmark bs_warnings)
add_executable(export_bench export_bench.cpp)
target_include_directories(export_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner)
target_link_libraries(export_bench PRIVATE bs::model benchmark::benchmark bs_warnings)
add_executable(recovery_bench recovery_bench.cpp)
target_include_directories(recovery_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner)
target_link_libraries(recovery_bench PRIVATE bs::model benchmark::benchmark bs_warnings)
