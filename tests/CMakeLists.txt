# The executable of a test, for bs_add_test and bs_add_display_test.
function(bs_test_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  qt_add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_link_libraries(${name} PRIVATE Qt6::Test bs_warnings ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    BS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BS_BINARY_DIR="${CMAKE_BINARY_DIR}")
endfunction()

# One Qt Test executable per unit. bs_add_test(NAME SOURCES... LIBS ...) registers it with CTest
# and runs it on Qt's offscreen platform.
function(bs_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;ARGS" ${ARGN})
  bs_test_executable(${name} SOURCES ${ARG_SOURCES} LIBS ${ARG_LIBS})
  add_test(NAME ${name} COMMAND ${name} ${ARG_ARGS})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

# A test that needs a display with OpenGL (the 3D view): run through xvfb-run, Mesa's software
# renderer, on the xcb platform. .ci/setup installs xvfb-run; without it the test fails and says so.
find_program(XVFB_RUN xvfb-run)
function(bs_add_display_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;ARGS" ${ARGN})
  bs_test_executable(${name} SOURCES ${ARG_SOURCES} LIBS ${ARG_LIBS})
  if(XVFB_RUN)
    add_test(NAME ${name}
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1200x24" $<TARGET_FILE:${name}> ${ARG_ARGS})
  else()
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo
             "xvfb-run is not installed: run .ci/setup (packages xvfb, xauth)")
    set_tests_properties(${name} PROPERTIES WILL_FAIL TRUE)
  endif()
  set(environment "QT_QPA_PLATFORM=xcb")
  # Under the sanitizer preset LeakSanitizer is off for these tests alone: at exit, libdbus (of
  # Qt's xcb platform) and Mesa's driver, unloaded by then, leave a few blocks (1144 bytes) that
  # LeakSanitizer cannot attribute to a module, so no suppression can name them. The address and
  # undefined-behaviour checks stay on; every other test still checks for leaks.
  if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
    list(APPEND environment "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${environment}")
endfunction()

add_subdirectory(planner)
add_subdirectory(model)
add_subdirectory(app)
add_subdirectory(widgets)
add_subdirectory(packaging)
add_subdirectory(translations)
add_subdirectory(assets)
# The readers as the fuzz targets feed them: their committed inputs replayed in every build, and
# with BS_FUZZ=ON (Clang) the libFuzzer targets and their bounded CTest runs.
add_subdirectory(fuzz)
