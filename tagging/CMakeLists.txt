# rf_tagging: the project file (parameters, geometry, parts with roles and materials, joints, supports and
# loads placed on parts) resolved into the explicit model of the topology stage.
add_library(rf_tagging
  parameters.cpp
  project_yaml.cpp
  bending_actuation.cpp
  beam_yaml.cpp
  contact_frame.cpp
  resolve_project.cpp
)
target_link_libraries(rf_tagging PUBLIC rf_topology rf_importer yaml-cpp PRIVATE muparser::muparser)
rodforge_warnings(rf_tagging)
