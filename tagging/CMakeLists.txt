# rf_tagging: the project file (parameters, geometry, parts with roles and materials, joints, supports and
# loads placed on parts) resolved into the explicit model (model::Spec), in passes over what has been found.
add_library(rf_tagging
  parameters.cpp
  project_yaml.cpp
  project_items.cpp
  import_geometry.cpp
  select_parts.cpp
  make_beams.cpp
  make_bodies.cpp
  place_joints.cpp
  place_supports.cpp
  place_loads.cpp
  bending_actuation.cpp
  contact_frame.cpp
  resolve_project.cpp
)
target_link_libraries(rf_tagging PUBLIC rf_model rf_topology rf_importer yaml-cpp PRIVATE muparser::muparser)
rodforge_warnings(rf_tagging)
