# model: the project document and its file formats, on Qt Core (no Widgets).
add_library(model STATIC
  include/model/project.h
  include/model/messages.h
  include/model/time_rounding.h
  include/model/pipeline.h
  src/project.cpp
  src/messages.cpp
  src/json_text.h
  include/model/atomic_file.h
  src/atomic_file.cpp
  src/input_file.h
  src/input_file.cpp
  src/json_keys.h
  src/json_keys.cpp
  src/pipeline.cpp
  src/project_reader.cpp
  src/project_reader.h
  src/project_writer.cpp
)
add_library(bs::model ALIAS model)
target_include_directories(model PUBLIC include)
target_link_libraries(model PUBLIC bs::planner Qt6::Core PRIVATE bs_warnings)
# Every user-visible string is QStringLiteral / QLatin1String / translate(): no silent casts.
target_compile_definitions(model PRIVATE QT_NO_CAST_FROM_ASCII)

# Platform presets, read as ":/presets/<name>.json". For a static library Qt compiles the resource
# into an object library that is linked into every executable using `model` (so its static
# initialiser runs there and no Q_INIT_RESOURCE is needed); tests/model checks that it works.
qt_add_resources(model "presets"
  PREFIX "/presets"
  BASE ${PROJECT_SOURCE_DIR}/assets/presets
  FILES ${PROJECT_SOURCE_DIR}/assets/presets/g-balance.json
)

# The open document as the window edits it: undo commands, the via-point item model. QUndoStack
# is in Qt GUI since Qt 6 (no Widgets here).
target_sources(model PRIVATE
  include/model/document.h
  include/model/commands.h
  include/model/via_point_model.h
  src/document.cpp
  src/commands.cpp
  src/via_point_model.cpp
)
target_link_libraries(model PUBLIC Qt6::Gui)

# Motion files, their independent verification, the scene link and the glTF animation (Assimp).
target_sources(model PRIVATE
  include/model/motion_file.h
  include/model/motion_verify.h
  include/model/scene_link.h
  include/model/scene_mesh.h
  include/model/gltf_export.h
  include/model/curves_csv.h
  src/curves_csv.cpp
  src/sha256.h
  src/sha256.cpp
  src/motion_file.cpp
  src/motion_verify.cpp
  src/motion_verify_samples.h
  src/motion_verify_samples.cpp
  src/motion_verify_json.cpp
  src/motion_verify_json_reader.h
  src/motion_verify_json_reader.cpp
  src/motion_verify_csv.cpp
  src/motion_verify_gltf.cpp
  src/scene_link.cpp
  src/scene_mesh.cpp
  src/gltf_export.cpp
)
target_link_libraries(model PRIVATE assimp::assimp OpenSSL::Crypto)

# One parser and one set of bounds for a value typed or pasted into the via-point table.
target_sources(model PRIVATE
  include/model/cell_value.h
  src/cell_value.cpp
)

# Ground acceleration records for the earthquake generator (issue 10).
target_sources(model PRIVATE
  include/model/ground_motion.h
  src/ground_motion.cpp
)
# The vehicle recordings of washout segments (issue 10).
target_sources(model PRIVATE
  include/model/vehicle_recording.h
  src/vehicle_recording.cpp
)
# From the session document to the planner's session (issue 10).
target_sources(model PRIVATE
  include/model/session_input.h
  src/session_input.cpp
)
# The session document (issue 10): the segments' kinds and their file names.
target_sources(model PRIVATE
  include/model/session.h
  src/session.cpp
)

# Balance assessment from a recording (issue 13): the sway measures of the centre of gravity of
# eq. (24)-(25), per phase between the recording's events.
target_sources(model PRIVATE
  include/model/assessment.h
  src/assessment.cpp
)
# The one reader of delimited text files (recordings, vehicle recordings, ground motion records)
# and the active-mode and assessment recordings it reads (issue 13).
target_sources(model PRIVATE
  src/delimited_text.h
  src/delimited_text.cpp
  include/model/recording.h
  src/recording.cpp
)
# A recording of the trainee's joints becomes a project of pinned via points (issue 13).
target_sources(model PRIVATE
  include/model/recording_import.h
  src/recording_import.cpp
)
# The one bounded way Assimp reads a file from outside: regular files within a size, validated.
target_sources(model PRIVATE
  src/scene_import.h
  src/scene_import.cpp
)
bs_precompile(model model)
# Crash recovery (issue 14): the window's recovery files, their locks and the leftovers of a crash.
target_sources(model PRIVATE
  include/model/recovery.h
  src/recovery.cpp
)
