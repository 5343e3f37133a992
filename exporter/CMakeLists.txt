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
# PNG copies of the plots: librsvg renders the SVG we write, in a module loaded on the first plot
# (exporter/png_module.cpp, the only unit that includes librsvg and cairo), so that runs without PNG plots do not
# load its 40 libraries.
find_package(PkgConfig REQUIRED)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0 cairo)
add_library(rf_png_module MODULE png_module.cpp)
target_link_libraries(rf_png_module PRIVATE PkgConfig::RSVG)
set_target_properties(rf_png_module PROPERTIES PREFIX "lib" OUTPUT_NAME "rodforge_png")
rodforge_warnings(rf_png_module)
add_dependencies(rf_exporter rf_png_module)
target_compile_definitions(rf_exporter PRIVATE RODFORGE_PNG_MODULE_PATH="$<TARGET_FILE:rf_png_module>"
                                               RODFORGE_PNG_MODULE_NAME="$<TARGET_FILE_NAME:rf_png_module>")
target_link_libraries(rf_exporter PRIVATE ${CMAKE_DL_LIBS})
find_package(ZLIB REQUIRED)  # VTK's zlib-compressed appended arrays for the surface series
target_link_libraries(rf_exporter PRIVATE ZLIB::ZLIB)
rodforge_warnings(rf_exporter)
