# The command line, run as a separate process: exit codes, JSON, overrides and bad input.
bs_add_test(tst_command_line SOURCES tst_command_line.cpp LIBS Qt6::Core)
target_compile_definitions(tst_command_line PRIVATE
  BS_APP_BINARY="$<TARGET_FILE:balance-studio>" BS_VERSION="${PROJECT_VERSION}")
add_dependencies(tst_command_line balance-studio)
# --export, --verify and --report, run as separate processes with no display.
bs_add_test(tst_export_cli SOURCES tst_export_cli.cpp app_run.h LIBS Qt6::Core)
target_compile_definitions(tst_export_cli PRIVATE BS_APP_BINARY="$<TARGET_FILE:balance-studio>")
add_dependencies(tst_export_cli balance-studio)
# --report: what the PNG shows (colours of the curves, via-point lines, an infeasible plan marked).
bs_add_test(tst_report SOURCES tst_report.cpp LIBS Qt6::Gui bs::widgets)
target_compile_definitions(tst_report PRIVATE BS_APP_BINARY="$<TARGET_FILE:balance-studio>")
add_dependencies(tst_report balance-studio)
# The one argument parser: --option=value everywhere, the window without a display, non-projects.
bs_add_test(tst_cli_parser SOURCES tst_cli_parser.cpp app_run.h LIBS Qt6::Core)
target_compile_definitions(tst_cli_parser PRIVATE BS_APP_BINARY="$<TARGET_FILE:balance-studio>")
add_dependencies(tst_cli_parser balance-studio)
# --report of an infeasible plan words why as --plan does (in the user's language).
bs_add_test(tst_report_banner SOURCES tst_report_banner.cpp ${PROJECT_SOURCE_DIR}/app/src/report.cpp
            LIBS Qt6::Gui bs::widgets)
target_include_directories(tst_report_banner PRIVATE ${PROJECT_SOURCE_DIR}/app/src)
# Issue 9's timing on the command line: arrival times, holds, the margin, unmet pins,
# --find-shortest-time, bad timing, and a timed export that passes --verify.
bs_add_test(tst_timing_cli SOURCES tst_timing_cli.cpp app_run.h LIBS Qt6::Core)
target_compile_definitions(tst_timing_cli PRIVATE BS_APP_BINARY="$<TARGET_FILE:balance-studio>")
add_dependencies(tst_timing_cli balance-studio)
# --find-shortest-time against a bisection over --plan runs (issue 9).
bs_add_test(tst_shortest_time_cli SOURCES tst_shortest_time_cli.cpp app_run.h LIBS Qt6::Core)
target_compile_definitions(tst_shortest_time_cli PRIVATE BS_APP_BINARY="$<TARGET_FILE:balance-studio>")
add_dependencies(tst_shortest_time_cli balance-studio)
# --at SECONDS with --screenshot (issue 11): the parser in-process, its mistakes as a process.
bs_add_test(tst_cli_at SOURCES tst_cli_at.cpp app_run.h ${PROJECT_SOURCE_DIR}/app/src/cli_parser.cpp
            LIBS bs::model)
target_include_directories(tst_cli_at PRIVATE ${PROJECT_SOURCE_DIR}/app/src)
target_compile_definitions(tst_cli_at PRIVATE BS_APP_BINARY="$<TARGET_FILE:balance-studio>")
add_dependencies(tst_cli_at balance-studio)
# --screenshot --at under a display (issue 11): the same time the same picture, another time
# another; --at after the end writes nothing and exits 1.
bs_add_display_test(tst_screenshot_at SOURCES tst_screenshot_at.cpp app_run.h LIBS Qt6::Gui)
target_compile_definitions(tst_screenshot_at PRIVATE BS_APP_BINARY="$<TARGET_FILE:balance-studio>")
add_dependencies(tst_screenshot_at balance-studio)
# --import-recording (issue 13), run as a script runs it: a recording written in the test becomes
# a project that plans, exports and verifies; the summary, --json, the mistakes and bad input.
bs_add_test(tst_cli_import SOURCES tst_cli_import.cpp app_run.h LIBS Qt6::Core)
target_compile_definitions(tst_cli_import PRIVATE BS_APP_BINARY="$<TARGET_FILE:balance-studio>")
add_dependencies(tst_cli_import balance-studio)
# Issue 13: --assess, its JSON against a synthetic circle, phases, range, --compare, the PDF
# report and the newcomer's mistakes.
bs_add_test(tst_cli_assess SOURCES tst_cli_assess.cpp app_run.h LIBS Qt6::Core)
target_compile_definitions(tst_cli_assess PRIVATE BS_APP_BINARY="$<TARGET_FILE:balance-studio>")
add_dependencies(tst_cli_assess balance-studio)
# Issue 14 from the command line: devices, FIFOs and folders as inputs, duplicated keys, absurd
# declared limits, a write that fails for real (RLIMIT_FSIZE), --total-time's bounds.
bs_add_test(tst_cli_hostile SOURCES tst_cli_hostile.cpp app_run.h LIBS Qt6::Core)
target_compile_definitions(tst_cli_hostile PRIVATE BS_APP_BINARY="$<TARGET_FILE:balance-studio>")
add_dependencies(tst_cli_hostile balance-studio)
