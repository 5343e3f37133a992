# rf_exporter: results out (tables, summary, ParaView series, deformed meshes, animation, report);
# pure functions of the model and the solution.
add_library(rf_exporter
  atomic_file.cpp
  write_energy.cpp
  write_joints.cpp
  write_controllers.cpp
  write_results.cpp
  write_modes.cpp
  read_modes.cpp
  write_linear.cpp
  sink.cpp
  result_writer.cpp
  tables_sink.cpp
  vtk_sink.cpp
  animation_sink.cpp
  meshes_sink.cpp
  plots_sink.cpp
  report_sink.cpp
  part_reports.cpp
  skin.cpp
  vtk_writer.cpp
  gltf_writer.cpp
  mesh_writer.cpp
  report.cpp
  svg_to_png.cpp
)
target_link_libraries(rf_exporter PUBLIC rf_solver PRIVATE nlohmann_json::nlohmann_json assimp::assimp)
# part_reports.cpp: the report files of `rodforge build`, from topology's extracted beams
target_link_libraries(rf_exporter PRIVATE rf_topology)
# PNG copies of the plots: librsvg renders the SVG we write (only exporter/svg_to_png.cpp includes it).
find_package(PkgConfig REQUIRED)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0 cairo)
target_link_libraries(rf_exporter PRIVATE PkgConfig::RSVG)
find_package(ZLIB REQUIRED)  # VTK's zlib-compressed appended arrays for the surface series
target_link_libraries(rf_exporter PRIVATE ZLIB::ZLIB)
rodforge_warnings(rf_exporter)
