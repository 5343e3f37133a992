# rf_model: the model file's own library: the Spec (model/spec.hpp), its reader and compiler to the solver's
# Model, the closed-form section shapes and the analysis options. No CGAL or OpenCASCADE here: a program that
# only reads and solves model files links this and rf_solver.
add_library(rf_model
  key_table.cpp
  number_at_path.cpp
  referenced_files.cpp
  model_keys.cpp
  yaml_reader.cpp
  read_spec.cpp
  read_sections.cpp
  read_beams.cpp
  read_rigid_bodies.cpp
  read_time_profile.cpp
  read_joints.cpp
  read_loads.cpp
  read_analysis.cpp
  read_surfaces.cpp
  read_controllers.cpp
  compile_model.cpp
  run_size.cpp
  section_shapes.cpp
  write_spec.cpp
  compare_spec.cpp
)
target_link_libraries(rf_model PUBLIC rf_common rf_solver PRIVATE yaml-cpp)
rodforge_warnings(rf_model)
