include(GoogleTest)

# The tests' shared helpers (tests/test_utils/). paths.cpp is the only test unit that knows the build's paths,
# so every other test unit compiles the same in every build tree.
add_library(rf_test_utils STATIC test_utils/paths.cpp)
target_include_directories(rf_test_utils PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(rf_test_utils PRIVATE RODFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 RODFORGE_EXE="$<TARGET_FILE:rodforge>")
rodforge_warnings(rf_test_utils)

function(rodforge_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} rf_test_utils GTest::gmock GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

rodforge_test(lie_test solver/lie_test.cpp rf_solver)
rodforge_test(beam_element_test solver/beam_element_test.cpp rf_solver)
rodforge_test(read_spec_test model/read_spec_test.cpp rf_model)
rodforge_test(read_spec_values_test model/read_spec_values_test.cpp rf_model)
rodforge_test(read_surfaces_test model/read_surfaces_test.cpp rf_model)
rodforge_test(statics_validation_test validation/statics_validation_test.cpp rf_topology rf_solver)
rodforge_test(cli_test cli/cli_test.cpp nlohmann_json::nlohmann_json)
add_dependencies(cli_test rodforge)
rodforge_test(compile_model_test model/compile_model_test.cpp rf_model)
rodforge_test(write_spec_test model/write_spec_test.cpp rf_model)
# the models the sample projects resolve into, through the tagging stage
rodforge_test(write_spec_project_test model/write_spec_project_test.cpp rf_tagging rf_model)
# importer
foreach(t mass_properties union_mass_properties read_binary_stl repair_mesh read_formats bad_input real_data read_step read_urdf check_ply read_in_child)
  rodforge_test(${t}_test importer/${t}_test.cpp rf_importer)
endforeach()
target_link_libraries(read_formats_test PRIVATE assimp::assimp)
rodforge_test(inspect_cli_test cli/inspect_cli_test.cpp rf_importer nlohmann_json::nlohmann_json)
add_dependencies(inspect_cli_test rodforge)
# exporter: outputs read back by VTK (python3-vtk9), the Khronos glTF validator and assimp
rodforge_test(exporter_test exporter/exporter_test.cpp rf_exporter rf_topology rf_solver assimp::assimp nlohmann_json::nlohmann_json)
find_package(PNG REQUIRED)  # libpng decodes the PNG plots (libpng-dev)
rodforge_test(svg_to_png_test exporter/svg_to_png_test.cpp rf_exporter PNG::PNG)
rodforge_test(export_cli_test exporter/export_cli_test.cpp nlohmann_json::nlohmann_json)
add_dependencies(export_cli_test rodforge)
rodforge_test(dynamics_validation_test validation/dynamics_validation_test.cpp rf_topology rf_solver)
rodforge_test(joints_test solver/joints_test.cpp rf_solver)
rodforge_test(time_profile_test solver/time_profile_test.cpp rf_solver)
rodforge_test(joints_validation_test validation/joints_validation_test.cpp rf_topology rf_solver)
rodforge_test(driven_joints_validation_test validation/driven_joints_validation_test.cpp rf_topology rf_solver)
rodforge_test(grm_validation_test validation/grm_validation_test.cpp rf_topology rf_solver)
# schemas: the model-file schema against the C++ reader, through ajv (tools/)
rodforge_test(schema_test schemas/schema_test.cpp)
add_dependencies(schema_test rodforge)
# schemas: the reader's key tables against schemas/model.schema.json, key by key
rodforge_test(model_keys_test schemas/model_keys_test.cpp rf_model nlohmann_json::nlohmann_json)
# topology: section extraction
foreach(t slice_section section_properties shear_coefficients section_stiffness extract_beam)
  rodforge_test(${t}_test topology/${t}_test.cpp rf_topology)
endforeach()
rodforge_test(build_cli_test cli/build_cli_test.cpp rf_topology nlohmann_json::nlohmann_json)
add_dependencies(build_cli_test rodforge)
# topology: skeleton centerlines; the real parts come from ../shared/data/real
rodforge_test(skeleton_centerline_test topology/skeleton_centerline_test.cpp rf_skeleton rf_importer)
# tagging: project files, and the active stress that pneumatic actuation resolves into
rodforge_test(actuation_validation_test validation/actuation_validation_test.cpp rf_topology rf_solver)
rodforge_test(project_test tagging/project_test.cpp rf_tagging rf_topology rf_solver)
rodforge_test(project_samples_test cli/project_samples_test.cpp assimp::assimp nlohmann_json::nlohmann_json)
add_dependencies(project_samples_test rodforge)
rodforge_test(real_projects_test tagging/real_projects_test.cpp rf_tagging rf_topology rf_solver)
rodforge_test(mesh_build_forms_test tagging/mesh_build_forms_test.cpp rf_tagging rf_topology)
# exporter: CAD soft parts through build and solve, and the binding's junction blending
rodforge_test(skin_cli_test exporter/skin_cli_test.cpp rf_topology assimp::assimp nlohmann_json::nlohmann_json)
add_dependencies(skin_cli_test rodforge)
rodforge_test(skin_binding_test exporter/skin_binding_test.cpp rf_exporter rf_topology rf_solver)
rodforge_test(branched_skin_test exporter/branched_skin_test.cpp rf_exporter rf_topology rf_solver)
rodforge_test(gltf_writer_test exporter/gltf_writer_test.cpp rf_exporter nlohmann_json::nlohmann_json)
# the dispatcher of a run's sinks (exporter/result_writer.hpp)
rodforge_test(result_writer_test exporter/result_writer_test.cpp rf_exporter rf_model rf_solver)
# solver: the static and dynamic solvers' steps, state and argument checks
rodforge_test(static_solver_test solver/static_solver_test.cpp rf_model)
rodforge_test(dynamic_solver_test solver/dynamic_solver_test.cpp rf_model)
# tagging passes, each from hand-made items (tests/tagging/pass_fixtures.hpp) rather than a project file
rodforge_test(tagging_passes_test tagging/select_parts_test.cpp rf_tagging rf_topology)
target_sources(tagging_passes_test PRIVATE tagging/make_beams_test.cpp tagging/make_bodies_test.cpp
                                           tagging/place_joints_test.cpp tagging/place_supports_test.cpp
                                           tagging/place_loads_test.cpp)
