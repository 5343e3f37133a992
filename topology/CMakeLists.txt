# rf_topology: the model file (YAML) to Spec, and Spec to the solver's compiled Model.
add_library(rf_topology
  load_spec.cpp
  compile_model.cpp
  section_shapes.cpp
)
# Section extraction (issue 5): CGAL stays in slice_section.cpp and section_properties.cpp.
target_sources(rf_topology PRIVATE
  section_geometry.cpp
  polyline.cpp
  slice_section.cpp
  section_properties.cpp
  swept_mesh.cpp
  section_stiffness.cpp
  fast_path_centerline.cpp
  extract_beam.cpp
)
target_link_libraries(rf_topology PUBLIC rf_common rf_solver rf_importer PRIVATE yaml-cpp CGAL::CGAL)
rodforge_warnings(rf_topology)
