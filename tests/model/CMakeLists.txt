# The model library: project files, presets and the conversion to the planner's input.
bs_add_test(tst_project SOURCES tst_project.cpp project_compare.h LIBS bs::model)
bs_add_test(tst_plan_input SOURCES tst_plan_input.cpp LIBS bs::model)
