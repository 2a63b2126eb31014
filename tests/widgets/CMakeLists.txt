# The window's parts: the document and its item model (model/), the panels, the charts and the
# planning runner (widgets/). All run offscreen; none sleeps to wait for a thread.
bs_add_test(tst_document SOURCES tst_document.cpp LIBS bs::model)
target_include_directories(tst_document PRIVATE ${PROJECT_SOURCE_DIR}/tests/model)
bs_add_test(tst_main_window SOURCES tst_main_window.cpp LIBS bs::widgets)
target_include_directories(tst_main_window PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner)
# The dialogs are private to widgets; the window test drives the scene dialog directly.
target_include_directories(tst_main_window PRIVATE ${PROJECT_SOURCE_DIR}/widgets/src)
# Sanitizer builds plan many times slower than the default one: the widget tests' waits for a plan
# are scaled by BS_TEST_TIME_SCALE (they assert no time, they only must not give up too early).
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(bs_test_time_scale 20)
else()
  set(bs_test_time_scale 1)
endif()
target_compile_definitions(tst_main_window PRIVATE BS_TEST_TIME_SCALE=${bs_test_time_scale})
# The state of the plan on display: out of date, export reasons, stages, search (issue 8).
bs_add_test(tst_plan_state SOURCES tst_plan_state.cpp LIBS bs::widgets)
target_include_directories(tst_plan_state PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner)
target_compile_definitions(tst_plan_state PRIVATE BS_TEST_TIME_SCALE=${bs_test_time_scale})
# The window's polish: summary verdicts, keys, the tab chain, focus, menus, dialogs, zoom and pan.
bs_add_test(tst_window_polish SOURCES tst_window_polish.cpp window_fixture.h LIBS bs::widgets)
target_include_directories(tst_window_polish PRIVATE ${PROJECT_SOURCE_DIR}/widgets/src
                                                     ${PROJECT_SOURCE_DIR}/tests/planner)
target_compile_definitions(tst_window_polish PRIVATE BS_TEST_TIME_SCALE=${bs_test_time_scale})
# Preferences > Language: the choice survives a restart (a second process reads it back).
bs_add_test(tst_language SOURCES tst_language.cpp LIBS bs::widgets)
target_include_directories(tst_language PRIVATE ${PROJECT_SOURCE_DIR}/widgets/src)
# Editing keeps a project whole (issue 8: cues, Save As, typed numbers, the reach column).
bs_add_test(tst_editing SOURCES tst_editing.cpp LIBS bs::widgets)
# The window's export: same samples as the command line, the dialog, failure, close while running.
bs_add_test(tst_export_window SOURCES tst_export_window.cpp LIBS bs::widgets)
target_include_directories(tst_export_window PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner
                                                     ${PROJECT_SOURCE_DIR}/widgets/src)
target_compile_definitions(tst_export_window PRIVATE BS_APP_BINARY="$<TARGET_FILE:balance-studio>")
add_dependencies(tst_export_window balance-studio)
# The window's words from the model, and agreeing with themselves (issue 8, review gaps): an
# infeasible plan, cues removed on redo, the reach line, an exception in the export worker.
bs_add_test(tst_window_wording SOURCES tst_window_wording.cpp window_fixture.h LIBS bs::widgets)
target_include_directories(tst_window_wording PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner)
target_compile_definitions(tst_window_wording PRIVATE BS_TEST_TIME_SCALE=${bs_test_time_scale})
# A failed plan with no curve is explained by the model's wording, not the planner's log line.
bs_add_test(tst_worded_failures SOURCES tst_worded_failures.cpp LIBS bs::widgets)
target_include_directories(tst_worded_failures PRIVATE ${PROJECT_SOURCE_DIR}/widgets/src)
# A small screen (issue 8, item 21): the legend at 1024x700, the via-point table at first start.
bs_add_test(tst_small_screen_layout SOURCES tst_small_screen_layout.cpp LIBS bs::widgets)
add_dependencies(tst_small_screen_layout balance-studio) # its .qm files
# The window's side of timing (issue 9): timing columns, holds, pins and cues on the charts, a
# chart click that selects the row behind it, the limit margin, the shortest time with holds.
bs_add_test(tst_timing_window SOURCES tst_timing_window.cpp window_fixture.h LIBS bs::widgets)
target_include_directories(tst_timing_window PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner
                                                     ${PROJECT_SOURCE_DIR}/widgets/src)
target_compile_definitions(tst_timing_window PRIVATE BS_TEST_TIME_SCALE=${bs_test_time_scale})
# The session in the window (issue 10): the timeline strip, the segment form and its preview, a
# via_points block's table, a planned session's bands and a failed segment's message.
bs_add_test(tst_session_window SOURCES tst_session_window.cpp window_fixture.h LIBS bs::widgets)
target_include_directories(tst_session_window PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner
                                                      ${PROJECT_SOURCE_DIR}/widgets/src)
target_compile_definitions(tst_session_window PRIVATE BS_TEST_TIME_SCALE=${bs_test_time_scale})
# One clock in the window (issue 11): playhead, pose read-out and 3D view follow it; playback at 1x
# over a 60 s script ends on time and stops when the plan changes.
bs_add_test(tst_playback_window SOURCES tst_playback_window.cpp window_fixture.h LIBS bs::widgets)
target_include_directories(tst_playback_window PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner
                                                       ${PROJECT_SOURCE_DIR}/widgets/src)
target_compile_definitions(tst_playback_window PRIVATE BS_TEST_TIME_SCALE=${bs_test_time_scale})
# The one clock and the transport bar (issue 11): 60 s at 1x ends at 60 s +- a frame with the event
# loop free, 0.25x and 2x, late frames, pause, steps, the scrubber, the read-out, keys, language.
bs_add_test(tst_playback SOURCES tst_playback.cpp LIBS bs::widgets)
# The workers of the dialogs and previews hand results to the GUI thread and are waited for.
bs_add_test(tst_workers SOURCES tst_workers.cpp LIBS bs::widgets)
target_include_directories(tst_workers PRIVATE ${PROJECT_SOURCE_DIR}/widgets/src)
# The pose page and the playhead (issue 11): curves through the via points, the exact read-out,
# zoom shared by both pages, the playhead drawn, dragged and set by a click.
bs_add_test(tst_pose_charts SOURCES tst_pose_charts.cpp LIBS bs::widgets)
target_include_directories(tst_pose_charts PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner
                                                   ${PROJECT_SOURCE_DIR}/widgets/src)
# The 3D view (issue 11) drawn, under Xvfb (bs_add_display_test).
bs_add_display_test(tst_platform_view SOURCES tst_platform_view.cpp platform_view_fixture.h
                    LIBS bs::widgets)
target_include_directories(tst_platform_view PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner)
# The 3D view offscreen (issue 11): the placeholder; pose, limit use and caption without drawing.
bs_add_test(tst_platform_view_offscreen
  SOURCES tst_platform_view_offscreen.cpp platform_view_fixture.h LIBS bs::widgets)
target_include_directories(tst_platform_view_offscreen PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner)
# The 3D view in the window (issue 11), under Xvfb: the window's grab (what --screenshot writes)
# shows it, another clock time another picture, the same time the same pixels.
bs_add_display_test(tst_window_3d SOURCES tst_window_3d.cpp window_fixture.h LIBS bs::widgets)
target_include_directories(tst_window_3d PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner)
target_compile_definitions(tst_window_3d PRIVATE BS_TEST_TIME_SCALE=${bs_test_time_scale})
# Issue 13 in the window: File > Import recording and Tools > Assess balance (the comparison, the
# phases, the report), with the bundled weight shift.
bs_add_test(tst_recording_window SOURCES tst_recording_window.cpp window_fixture.h LIBS bs::widgets)
target_include_directories(tst_recording_window PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner)
target_compile_definitions(tst_recording_window PRIVATE BS_TEST_TIME_SCALE=${bs_test_time_scale})
# Autosave and recovery (issue 14): the recovery file, a clean close and a save, the offer after a
# crash (a real window process killed with SIGKILL), the file changed on disk, a save over it.
bs_add_test(tst_autosave SOURCES tst_autosave.cpp window_fixture.h LIBS bs::widgets)
target_include_directories(tst_autosave PRIVATE ${PROJECT_SOURCE_DIR}/widgets/src
                                                ${PROJECT_SOURCE_DIR}/tests/planner)
target_compile_definitions(tst_autosave PRIVATE BS_TEST_TIME_SCALE=${bs_test_time_scale})
target_compile_definitions(tst_autosave PRIVATE BS_APP_BINARY="$<TARGET_FILE:balance-studio>")
add_dependencies(tst_autosave balance-studio)
