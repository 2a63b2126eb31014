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
