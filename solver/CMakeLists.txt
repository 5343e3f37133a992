# rf_solver: the geometrically exact multibody solver; builds with Eigen alone (plus rf_common, KLU and the
# header-only Spectra).
add_library(rf_solver
  lie/so3.cpp
  lie/se3.cpp
  beam_element.cpp
  assembly.cpp
  inertia.cpp
  dynamic_solver.cpp
  static_solver.cpp
  joints.cpp
  time_profile.cpp
  initial_state.cpp
  state.cpp
  band_lu.cpp
  sparse_lu.cpp
  rest_linearisation.cpp
  modal_analysis.cpp
  state_space.cpp
  controllers.cpp
  input_names.cpp
)
target_link_libraries(rf_solver PUBLIC rf_common PRIVATE SuiteSparse::KLU Spectra::Spectra)
rodforge_warnings(rf_solver)
