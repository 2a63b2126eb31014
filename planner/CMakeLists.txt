# planner: Stewart kinematics, joint-space splines, the jerk objective, limits, time policies,
# the SQP optimiser and the independent verification. C++20, Eigen, NLopt, LAPACK; no Qt.
add_library(planner STATIC
  src/kinematics.cpp
  src/layout.cpp
  src/forward_kinematics.cpp
  src/spline.cpp
  src/spline_problem.cpp
  src/spline_problem.h
  src/optimizer.cpp
  src/optimizer.h
  src/input_check.cpp
  src/plan.cpp
  src/solver.cpp
  src/solver.h
  src/types.cpp
  src/verify.cpp
  src/windowed.cpp
  src/newton.cpp
  src/time_scaling.cpp
  src/session.cpp
)
add_library(bs::planner ALIAS planner)
target_include_directories(planner PUBLIC include PRIVATE src ${LAPACKE_INCLUDE_DIR})
target_link_libraries(planner
  PUBLIC Eigen3::Eigen
  PRIVATE ${BS_NLOPT} ${LAPACKE_LIBRARY} LAPACK::LAPACK bs_warnings)
set_target_properties(planner PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The motion generators of the passive-mode sessions (issue 10).
target_sources(planner PRIVATE src/generators.cpp)
# The classical washout of the passive-mode sessions (issue 10); the matrix exponential of its
# exact discretisation comes from Eigen's unsupported MatrixFunctions.
target_sources(planner PRIVATE src/washout.cpp)
# The estimated centre of gravity of eq. (24)-(25), for recordings (issue 13).
target_sources(planner PRIVATE src/body_cog.cpp)
# The sway measures of posturography (issue 13): the F quantiles of the confidence ellipse and
# ellipsoid from Boost.Math (header-only), the spectrum from Eigen's unsupported FFT.
target_sources(planner PRIVATE src/sway.cpp)
target_link_libraries(planner PRIVATE Boost::headers)
bs_precompile(planner planner)
