# widgets: the main window and its parts (Qt Widgets, Qt Charts). The document and its undo
# commands are in model; this library only shows and edits them, and runs the planner off the
# GUI thread (PlanningRunner).
add_library(widgets STATIC
  include/widgets/chart_style.h
  include/widgets/main_window.h
  include/widgets/motion_exporter.h
  include/widgets/plan_charts.h
  include/widgets/playback_clock.h
  include/widgets/preferences.h
  include/widgets/planning_runner.h
  include/widgets/platform_dialog.h
  include/widgets/segment_form.h
  include/widgets/session_timeline.h
  include/widgets/summary_strip.h
  include/widgets/time_policy_panel.h
  include/widgets/transport_bar.h
  include/widgets/via_point_editor.h
  src/boundary_dialog.cpp
  src/boundary_dialog.h
  src/export_dialog.cpp
  src/export_dialog.h
  src/main_window.cpp
  src/motion_exporter.cpp
  src/plan_chart_view.cpp
  src/plan_chart_view.h
  src/plan_charts.cpp
  src/planning_runner.cpp
  src/platform_dialog.cpp
  src/playback_clock.cpp
  src/preferences.cpp
  src/preferences_dialog.cpp
  src/preferences_dialog.h
  src/scene_dialog.cpp
  src/scene_dialog.h
  src/segment_form.cpp
  src/session_timeline.cpp
  src/summary_strip.cpp
  src/time_policy_panel.cpp
  src/transport_bar.cpp
  src/via_point_editor.cpp
)
add_library(bs::widgets ALIAS widgets)
target_include_directories(widgets PUBLIC include PRIVATE src)
target_link_libraries(widgets PUBLIC bs::model Qt6::Widgets Qt6::Charts PRIVATE bs_warnings)
target_compile_definitions(widgets PRIVATE QT_NO_CAST_FROM_ASCII)

# The 3D view (issue 11): Qt Quick 3D in a QQuickWidget, its QML scene in a resource. For a static
# library Qt compiles the resource into an object library linked into every executable using
# `widgets` (so its initialiser runs there, no Q_INIT_RESOURCE).
target_sources(widgets PRIVATE
  include/widgets/platform_view.h
  src/platform_view.cpp
  src/platform_scene.h
  src/platform_geometry.h
  src/platform_geometry.cpp
)
qt_add_resources(widgets "platform_view_qml"
  PREFIX "/bs"
  BASE src
  FILES src/platform_view.qml
)
target_link_libraries(widgets PUBLIC Qt6::QuickWidgets PRIVATE Qt6::Quick Qt6::Quick3D)

# Active-mode recordings and balance assessment (issue 13): File > Import recording, the Assess
# balance dialog, and the assessment's drawings and PDF report (which --assess --report renders
# headless, with Qt GUI only).
target_sources(widgets PRIVATE
  include/widgets/assess_dialog.h
  include/widgets/assessment_report.h
  include/widgets/recording_import_dialog.h
  src/assess_dialog.cpp
  src/assessment_report.cpp
  src/recording_import_dialog.cpp
)
bs_precompile(widgets widgets)
# Autosave and crash recovery (issue 14): the recovery file, the offer after a crash, the file
# changed on disk by another program.
target_sources(widgets PRIVATE
  src/autosaver.h
  src/autosaver.cpp
  src/disk_watcher.h
  src/disk_watcher.cpp
  src/recovery_dialog.h
  src/recovery_dialog.cpp
)
# The one hand-over of a worker's result to the GUI thread, visible to ThreadSanitizer (issue 14).
target_sources(widgets PRIVATE src/gui_handover.h src/gui_handover.cpp)
