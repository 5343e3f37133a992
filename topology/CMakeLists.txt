# rf_topology: extraction of a soft part's beam (centerlines, sections cut from the surface, section properties
# and stiffness); CGAL stays in slice_section.cpp and section_properties.cpp here, and in rf_skeleton below.
add_library(rf_topology
  section_geometry.cpp
  polyline.cpp
  slice_section.cpp
  section_properties.cpp
  swept_mesh.cpp
  section_stiffness.cpp
  fast_path_centerline.cpp
  extract_beam.cpp
  separate_bodies.cpp
)
target_link_libraries(rf_topology PUBLIC rf_common rf_model rf_importer PRIVATE CGAL::CGAL)
rodforge_warnings(rf_topology)

# rf_skeleton: the CGAL part of the topology stage (skeleton centerlines, point-in-solid queries), its own
# library so that CGAL's headers and flags reach only these units; skeleton_centerline.cpp, the only unit
# with CGAL's skeletonization, takes about a minute and over a gigabyte to compile.
set(skeleton_unit skeleton_centerline.cpp)
if(RODFORGE_REUSE_HEAVY_UNITS_FROM)
  set(skeleton_unit "${RODFORGE_REUSE_HEAVY_UNITS_FROM}/topology/CMakeFiles/rf_skeleton.dir/skeleton_centerline.cpp.o")
  if(NOT EXISTS "${skeleton_unit}")
    message(FATAL_ERROR "RODFORGE_REUSE_HEAVY_UNITS_FROM: ${skeleton_unit} is missing; build that tree first")
  endif()
  message(STATUS "rf_skeleton: skeleton_centerline.cpp from ${RODFORGE_REUSE_HEAVY_UNITS_FROM} (not sanitized)")
endif()
add_library(rf_skeleton
  ${skeleton_unit}
  skeleton_graph.cpp
  centerline_polyline.cpp
  inside_surface.cpp
  fill_holes.cpp
)
target_link_libraries(rf_skeleton PUBLIC rf_common PRIVATE CGAL::CGAL CGAL::Eigen3_support)
rodforge_warnings(rf_skeleton)
target_link_libraries(rf_topology PUBLIC rf_skeleton)
# GCC 12 reports false -Wdangling-pointer (std::set nodes in CGAL's remeshing) and -Wmaybe-uninitialized
# (boost::optional in Side_of_triangle_mesh) from inside CGAL.
set(skeleton_unit_options -Wno-dangling-pointer -Wno-maybe-uninitialized)
if(RODFORGE_SANITIZE)
  # With ASan + UBSan and full debug information this unit took 6-8 minutes and 4.8 GB to compile (-O1
  # did not help); line tables (-g1) still give symbolised sanitizer reports (docs/benchmarks.md, Skeleton).
  list(APPEND skeleton_unit_options -g1)
endif()
# A unit of its own in a unity build too: the sanitizer tree links this object from the Release tree by name.
set_source_files_properties(skeleton_centerline.cpp PROPERTIES COMPILE_OPTIONS "${skeleton_unit_options}"
                                                               SKIP_UNITY_BUILD_INCLUSION ON)
