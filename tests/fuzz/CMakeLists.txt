# The readers of outside data as the fuzz targets feed them (fuzz_support.cpp), in every build:
# tst_fuzz_regressions replays the committed corpus and regression inputs through them.
add_library(bs_fuzz_support STATIC fuzz_support.h fuzz_support.cpp)
target_link_libraries(bs_fuzz_support PUBLIC bs::model PRIVATE bs_warnings)
target_compile_definitions(bs_fuzz_support PRIVATE QT_NO_CAST_FROM_ASCII)
bs_add_test(tst_fuzz_regressions SOURCES tst_fuzz_regressions.cpp LIBS bs_fuzz_support)

if(NOT BS_FUZZ)
  return()
endif()

# libFuzzer targets, one per reader (BS_FUZZ=ON with Clang; docs/fuzzing.md). Each links the
# instrumented model library and libFuzzer's main (-fsanitize=fuzzer); the sanitizers come from
# CMAKE_CXX_FLAGS (the `asan` preset: AddressSanitizer and UndefinedBehaviorSanitizer). The
# executables go to <build>/fuzz.
set(BS_FUZZ_TARGETS fuzz_project fuzz_motion_file fuzz_recording fuzz_vehicle_recording
                    fuzz_ground_motion fuzz_via_points fuzz_scene)
# The CTest entry of a target: its committed corpus and regressions, then a bounded number of
# mutations (seeded, so that a failure repeats), failing on any crash, leak, timeout or excess of
# memory. New inputs go to a folder of the build, never into the committed corpus; so do crashes.
set(BS_FUZZ_CTEST_RUNS 2000 CACHE STRING "Mutations each fuzz target's CTest entry runs")
set(BS_FUZZ_CTEST_SECONDS 5 CACHE STRING "The most seconds of mutations each CTest entry runs")
foreach(target IN LISTS BS_FUZZ_TARGETS)
  add_executable(${target} fuzz_target.cpp)
  # No QObject in the target itself: no moc run.
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz
                                             AUTOMOC OFF)
  target_link_libraries(${target} PRIVATE bs_fuzz_support bs_warnings)
  target_compile_definitions(${target} PRIVATE BS_FUZZ_TARGET="${target}")
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)

  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${target})
  file(MAKE_DIRECTORY ${work}/corpus ${work}/artifacts)
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  endif()
  add_test(NAME ${target}
           COMMAND ${target} -seed=1 -runs=${BS_FUZZ_CTEST_RUNS}
                   -max_total_time=${BS_FUZZ_CTEST_SECONDS} -timeout=30 -rss_limit_mb=2048
                   -max_len=65536 -artifact_prefix=${work}/artifacts/ ${work}/corpus ${inputs})
  set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT 120 ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endforeach()
# The targets alone, and the replay test: cmake --build build-asan --target fuzz_targets.
add_custom_target(fuzz_targets DEPENDS ${BS_FUZZ_TARGETS} tst_fuzz_regressions)
