# app: the executable balance-studio. main() stays thin; the arguments are parsed once
# (cli_parser.cpp), the headless actions call the model's pipeline (cli_actions.cpp) and print
# the summary or the JSON (cli_summary.cpp).
qt_add_executable(balance-studio
  src/main.cpp
  src/cli_parser.cpp
  src/cli_parser.h
  src/cli_summary.cpp
  src/cli_summary.h
  src/cli_actions.cpp
  src/cli_actions.h
  src/report.cpp
  src/report.h
)
target_link_libraries(balance-studio PRIVATE bs::model Qt6::Core bs_warnings)
# --export / --verify / --report: the motion files (model), the report's QPainter and QPdfWriter.
target_link_libraries(balance-studio PRIVATE Qt6::Gui)
target_compile_definitions(balance-studio PRIVATE BS_VERSION="${PROJECT_VERSION}"
                                                  QT_NO_CAST_FROM_ASCII)
# The window (`balance-studio [PROJECT]`, `--screenshot OUT.png [PROJECT]`).
target_sources(balance-studio PRIVATE src/window.cpp src/window.h src/translations.cpp
                                      src/translations.h)
target_link_libraries(balance-studio PRIVATE bs::widgets)
# The application icon, compiled in: the window never reads the source or install tree for it.
set(bs_icon_files)
foreach(size 16 24 32 48 64 128 256)
  list(APPEND bs_icon_files ${size}x${size}/apps/balance-studio.png)
endforeach()
list(TRANSFORM bs_icon_files PREPEND ${PROJECT_SOURCE_DIR}/assets/icons/hicolor/)
qt_add_resources(balance-studio "app_icons" PREFIX "/icons"
                 BASE ${PROJECT_SOURCE_DIR}/assets/icons/hicolor
                 FILES ${bs_icon_files})

# Translations: English in the source; translations/*.ts compiled into the program (":/i18n").
# `cmake --build build --target update_translations` runs lupdate over app, model and widgets.
file(GLOB_RECURSE bs_translatable_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/app/src/*.cpp ${PROJECT_SOURCE_DIR}/app/src/*.h
     ${PROJECT_SOURCE_DIR}/model/src/*.cpp ${PROJECT_SOURCE_DIR}/model/include/*.h
     ${PROJECT_SOURCE_DIR}/widgets/src/*.cpp ${PROJECT_SOURCE_DIR}/widgets/include/*.h)
qt_add_translations(balance-studio
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/balance-studio_zh_CN.ts
  SOURCES ${bs_translatable_sources}
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -no-obsolete -locations relative)
bs_precompile(balance-studio widgets)
