# model: the project document and its file formats, on Qt Core (no Widgets).
add_library(model STATIC
  include/model/project.h
  src/project.cpp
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
