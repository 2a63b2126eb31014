# app: the executable balance-studio. main() stays thin; the command line (parsing, headless
# planning, the summary and the JSON) is in command_line.cpp, which the window will share.
qt_add_executable(balance-studio
  src/main.cpp
  src/command_line.cpp
  src/command_line.h
  src/report.cpp
  src/report.h
)
target_link_libraries(balance-studio PRIVATE bs::model Qt6::Core bs_warnings)
# --export / --verify / --report: the motion files (model), the report's QPainter and QPdfWriter.
target_link_libraries(balance-studio PRIVATE Qt6::Gui)
target_compile_definitions(balance-studio PRIVATE BS_VERSION="${PROJECT_VERSION}"
                                                  QT_NO_CAST_FROM_ASCII)
# The window (`balance-studio [PROJECT]`, `--screenshot OUT.png [PROJECT]`).
target_sources(balance-studio PRIVATE src/window.cpp src/window.h)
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
