# The model library: project files, presets and the conversion to the planner's input.
bs_add_test(tst_project SOURCES tst_project.cpp project_compare.h LIBS bs::model)
bs_add_test(tst_plan_input SOURCES tst_plan_input.cpp LIBS bs::model)
# Motion files, their independent verification, the scene link and the glTF animation.
bs_add_test(tst_scene_link SOURCES tst_scene_link.cpp project_compare.h LIBS bs::model)
bs_add_test(tst_motion_file SOURCES tst_motion_file.cpp plan_example.h LIBS bs::model assimp::assimp)
bs_add_test(tst_gltf SOURCES tst_gltf.cpp plan_example.h LIBS bs::model assimp::assimp)
# The plan-and-export pipeline and the wording of the planner's codes (Chinese from the .qm).
bs_add_test(tst_pipeline SOURCES tst_pipeline.cpp LIBS bs::model)
add_dependencies(tst_pipeline balance-studio)
# The verifier's and the planner's words from one place, the option-free model text, the time
# rounding (Chinese from the .qm).
bs_add_test(tst_wording SOURCES tst_wording.cpp plan_example.h test_files.h LIBS bs::model)
add_dependencies(tst_wording balance-studio)
# The via points' timing in the document (issue 9): it follows every row edit, undo and redo.
bs_add_test(tst_timing_document SOURCES tst_timing_document.cpp LIBS bs::model)
# Issue 9's timing in the files: via_point_timing, the limit margin, cues at a time, the wording of
# the timing's errors, holds in motion files and their independent verification.
bs_add_test(tst_timing_files SOURCES tst_timing_files.cpp plan_example.h test_files.h LIBS bs::model)
# Ground acceleration records (CSV and PEER AT2) for the earthquake generator (issue 10).
bs_add_test(tst_ground_motion SOURCES tst_ground_motion.cpp LIBS bs::model)
# The vehicle recordings of washout segments and the bundled boat ride (issue 10).
bs_add_test(tst_vehicle_recording SOURCES tst_vehicle_recording.cpp test_files.h LIBS bs::model)
# Issue 10's session in the document: segment edits and their undo, the active script.
bs_add_test(tst_session_document SOURCES tst_session_document.cpp LIBS bs::model)
# Issue 10's session in project files: every kind and generator type, version 3, the messages.
bs_add_test(tst_session_files SOURCES tst_session_files.cpp project_compare.h test_files.h LIBS bs::model)
# Issue 10's sessions exported: a sine's spectrum through forward kinematics, fit to limits, and
# the bundled sessions' joins in the written pieces.
bs_add_test(tst_session_export SOURCES tst_session_export.cpp LIBS bs::model)
# The glTF export's poses follow the motion through planner::followPoses (issue 11).
bs_add_test(tst_platform_poses SOURCES tst_platform_poses.cpp LIBS bs::model)
# Issue 12: motion files written and verified in pieces; the verifier's reader of the samples
# against Qt's parser; the heap does not grow with the length.
bs_add_test(tst_motion_stream SOURCES tst_motion_stream.cpp plan_example.h LIBS bs::model)
target_include_directories(tst_motion_stream PRIVATE ${PROJECT_SOURCE_DIR}/model/src
                           ${PROJECT_SOURCE_DIR}/tests/planner)
# Issue 13: balance assessment of a recording, whole range and phases, against synthetic motions.
bs_add_test(tst_assessment SOURCES tst_assessment.cpp LIBS bs::model)
# Issue 13's recordings: the reader's formats, gaps and refusals; the bundled weight shift.
bs_add_test(tst_recording SOURCES tst_recording.cpp test_files.h LIBS bs::model)
# It re-runs assets/examples/tools/make_weight_shift.py: the bundled file is the script's output.
find_package(Python3 COMPONENTS Interpreter)
target_compile_definitions(tst_recording PRIVATE BS_PYTHON3="${Python3_EXECUTABLE}")
# Issue 13: a recording becomes a project of pinned via points (eq. (24)-(25)), clamped into the
# stroke, planned, exported and verified, saved and re-opened.
bs_add_test(tst_recording_import SOURCES tst_recording_import.cpp project_compare.h LIBS bs::model)
# Issue 14, limits on hostile input: folders, FIFOs, devices, unreadable and oversized files given
# to every reader; duplicated JSON keys; absurd declared limits in --verify; a failed write's cause.
bs_add_test(tst_hostile_inputs SOURCES tst_hostile_inputs.cpp plan_example.h LIBS bs::model)
target_include_directories(tst_hostile_inputs PRIVATE ${PROJECT_SOURCE_DIR}/model/src)
