# app: the executable balance-studio. main() stays thin; the command line (parsing, headless
# planning, the summary and the JSON) is in command_line.cpp, which the window will share.
qt_add_executable(balance-studio
  src/main.cpp
  src/command_line.cpp
  src/command_line.h
)
target_link_libraries(balance-studio PRIVATE bs::model Qt6::Core bs_warnings)
target_compile_definitions(balance-studio PRIVATE BS_VERSION="${PROJECT_VERSION}"
                                                  QT_NO_CAST_FROM_ASCII)
