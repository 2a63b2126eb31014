# Planner tests. They may reach the planner's private headers (planner/src) to check gradients.
set(planner_test_libs bs::planner Eigen3::Eigen ${BS_NLOPT})
bs_add_test(tst_kinematics SOURCES tst_kinematics.cpp paper_data.h LIBS ${planner_test_libs})
bs_add_test(tst_forward_kinematics SOURCES tst_forward_kinematics.cpp paper_data.h LIBS ${planner_test_libs})
bs_add_test(tst_spline SOURCES tst_spline.cpp paper_data.h LIBS ${planner_test_libs})
bs_add_test(tst_gradient SOURCES tst_gradient.cpp gradient_check.h random_script.h LIBS ${planner_test_libs})
bs_add_test(tst_plan SOURCES tst_plan.cpp paper_data.h random_script.h LIBS ${planner_test_libs})
# Property tests: seeded and sized from the command line (--cases N --seed S).
bs_add_test(tst_properties SOURCES tst_properties.cpp gradient_check.h random_script.h LIBS ${planner_test_libs}
            ARGS --cases 300 --seed 20261213)
foreach(t tst_gradient tst_plan tst_properties)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)
endforeach()
# Stages, monotone progress, the shortest-time search and cancel in every stage (issue 8).
bs_add_test(tst_plan_stages SOURCES tst_plan_stages.cpp paper_data.h random_script.h LIBS ${planner_test_libs})
# Pins, holds, interval bounds and the shortest feasible time with them (issue 9).
bs_add_test(tst_timing SOURCES tst_timing.cpp paper_data.h random_script.h LIBS ${planner_test_libs})
# Sessions: segments joined by transitions with matched velocity and acceleration (issue 10).
bs_add_test(tst_session SOURCES tst_session.cpp paper_data.h LIBS ${planner_test_libs})
# The motion generators of the sessions (issue 10): formulas, end derivatives, seeds.
bs_add_test(tst_generators SOURCES tst_generators.cpp LIBS ${planner_test_libs})
# The classical washout against its transfer functions (issue 10).
bs_add_test(tst_washout SOURCES tst_washout.cpp LIBS ${planner_test_libs})
# The pose track of a plan (issue 11): arrivals are the via points' poses to 1e-6 mm and deg.
bs_add_test(tst_pose_track SOURCES tst_pose_track.cpp paper_data.h LIBS ${planner_test_libs})
# The estimated centre of gravity of eq. (24)-(25) on hand-computed joints (issue 13).
bs_add_test(tst_body_cog SOURCES tst_body_cog.cpp LIBS ${planner_test_libs})
# The sway measures of posturography (issue 13) against closed forms, a table and seeded data.
bs_add_test(tst_sway SOURCES tst_sway.cpp LIBS ${planner_test_libs})
