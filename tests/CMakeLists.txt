# The tests that run the planning runner, the export worker, the playback clock or the dialogs'
# and the autosave's workers on threads: the ThreadSanitizer stage (the tsan preset) builds them
# alone (target thread_tests) and runs them by their label. The 3D view's display tests are not
# among them (Mesa's software renderer runs threads of its own that ThreadSanitizer cannot see
# into); its offscreen test, which reads scenes on a worker, is.
set(bs_thread_tests tst_plan_state tst_export_window tst_playback tst_playback_window
    tst_session_window tst_timing_window tst_main_window tst_editing
    tst_window_wording tst_worded_failures tst_recording_window tst_autosave
    tst_platform_view_offscreen tst_workers)

# Precompiled headers shared by the tests (BS_PCH): two thirds of a test's compile time is parsing
# Qt, Eigen and the standard library, and every test is one file, so a header of its own would be
# parsed as often as now. Each test reuses the header of a host built in its folder (Qt Test
# defines the folder, QT_TESTCASE_BUILDDIR) with its layer's libraries (the same Qt definitions,
# which a precompiled header must match). A test whose options do not match still builds, only
# without it, and -Winvalid-pch names it.
set(bs_pch_test_headers <QSignalSpy> <QTemporaryDir> <QTest>)
function(bs_test_pch name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  if("bs::widgets" IN_LIST ARG_LIBS)
    set(layer widgets)
  elseif("bs::model" IN_LIST ARG_LIBS OR "bs_fuzz_support" IN_LIST ARG_LIBS)
    set(layer model)
  else()
    # The planner's, or none of our libraries (a test that runs the program): the planner's
    # header, with Eigen's headers at hand in case this test's definitions do not match it and
    # it is read as text instead.
    set(layer planner)
    target_link_libraries(${name} PRIVATE Eigen3::Eigen)
  endif()
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  set(host bs_pch_${folder}_${layer})
  if(NOT TARGET ${host})
    add_executable(${host} ${PROJECT_SOURCE_DIR}/tests/pch_host.cpp)
    # No QObject in the host: no moc run, and no empty mocs_compilation.cpp to compile.
    set_target_properties(${host} PROPERTIES EXCLUDE_FROM_ALL ON AUTOMOC OFF)
    target_link_libraries(${host} PRIVATE Qt6::Test bs_warnings bs::${layer})
    target_compile_definitions(${host} PRIVATE
      BS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BS_BINARY_DIR="${CMAKE_BINARY_DIR}")
    target_precompile_headers(${host} PRIVATE ${bs_pch_${layer}_headers} ${bs_pch_test_headers})
  endif()
  target_precompile_headers(${name} REUSE_FROM ${host})
  # A test's moc output is included by its own source (tst_x.moc), so AUTOMOC's
  # mocs_compilation.cpp is empty: loading the header for it cost 4 s a test, 6 minutes of a
  # clean build's 56 (ninja log of a clean-clone CI run).
  set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/${name}_autogen/mocs_compilation.cpp
                              PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endfunction()

# The executable of a test, for bs_add_test and bs_add_display_test.
function(bs_test_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  qt_add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_link_libraries(${name} PRIVATE Qt6::Test bs_warnings ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    BS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BS_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(BS_PCH)
    bs_test_pch(${name} LIBS ${ARG_LIBS})
  endif()
endfunction()

# One Qt Test executable per unit. bs_add_test(NAME SOURCES... LIBS ...) registers it with CTest
# and runs it on Qt's offscreen platform.
function(bs_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;ARGS" ${ARGN})
  bs_test_executable(${name} SOURCES ${ARG_SOURCES} LIBS ${ARG_LIBS})
  add_test(NAME ${name} COMMAND ${name} ${ARG_ARGS})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  if(name IN_LIST bs_thread_tests)
    set_tests_properties(${name} PROPERTIES LABELS threads)
  endif()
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

add_custom_target(thread_tests DEPENDS ${bs_thread_tests})
