include(GoogleTest)

# The tests' shared helpers (tests/test_utils/). paths.cpp is the only test unit that knows the build's paths,
# so every other test unit compiles the same in every build tree.
add_library(rf_test_utils STATIC test_utils/paths.cpp)
target_include_directories(rf_test_utils PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(rf_test_utils PRIVATE RODFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 RODFORGE_EXE="$<TARGET_FILE:rodforge>")
rodforge_warnings(rf_test_utils)

# One test program per stage folder, its files named after the sources they test. ctest still sees every
# test on its own (gtest_discover_tests), each run in a process of its own; one program per folder links
# once and, in a unity build, compiles GoogleTest's and Eigen's templates once per batch.
#   rodforge_tests(NAME FOLDER FILES... LIBS libraries... [NEEDS targets the tests run...])
function(rodforge_tests name folder)
  cmake_parse_arguments(T "" "" "FILES;LIBS;NEEDS" ${ARGN})
  list(TRANSFORM T_FILES PREPEND "${folder}/")
  list(TRANSFORM T_FILES APPEND "_test.cpp")
  add_executable(${name} ${T_FILES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} rf_test_utils rf_leak_suppressions GTest::gmock GTest::gtest_main)
  if(T_NEEDS)
    add_dependencies(${name} ${T_NEEDS})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

rodforge_tests(common_tests common FILES utf8 csv_row LIBS rf_common)

rodforge_tests(solver_tests solver
  FILES lie beam_element joints time_profile
        sparse_lu                         # the linear solver's band and KLU paths against a dense LU
        band_lu                           # the hand-written band LU against LAPACK's
        static_solver dynamic_solver      # the solvers' steps, state and argument checks
        modal_analysis                    # modes about a state against closed forms
        state_space                       # the linear model against modes, differences and the dynamics
        controllers                       # the PID law, the sensor and the zero-order hold, sample by sample
  LIBS rf_solver rf_model LAPACK::LAPACK)

# step_dynamic allocates nothing after a warm-up step: a program of its own, since it replaces malloc to count
rodforge_tests(step_allocation_tests solver FILES step_allocation LIBS rf_solver rf_model)

rodforge_tests(model_tests model
  FILES read_spec read_spec_values read_surfaces compile_model write_spec run_size number_at_path
        read_controllers                  # controllers: each form read and compiled, the reader's refusals
        write_spec_project                # the models the sample projects resolve into, through tagging
  LIBS rf_tagging rf_model yaml-cpp)

# the readers' key tables against schemas/model.schema.json and study.schema.json, and the schemas against the
# readers through ajv
rodforge_tests(schema_tests schemas FILES model_keys schema LIBS rf_study rf_model nlohmann_json::nlohmann_json NEEDS rodforge)

rodforge_tests(importer_tests importer
  FILES mass_properties union_mass_properties read_binary_stl repair_mesh read_formats bad_input real_data
        read_step read_urdf check_ply read_in_child
  LIBS rf_importer assimp::assimp)

# section extraction, and skeleton centerlines of the real parts in ../shared/data/real
rodforge_tests(topology_tests topology
  FILES slice_section section_properties shear_coefficients section_stiffness extract_beam skeleton_centerline
        separate_bodies
  LIBS rf_topology rf_skeleton rf_importer)

# project files, and each tagging pass from hand-made items (tests/tagging/pass_fixtures.hpp)
rodforge_tests(tagging_tests tagging
  FILES project real_projects mesh_build_forms
        select_parts make_beams make_bodies place_joints place_supports place_loads
  LIBS rf_tagging rf_topology rf_solver)

# the solver against analytic and published solutions
rodforge_tests(validation_tests validation
  FILES statics_validation dynamics_validation joints_validation driven_joints_validation grm_validation
        actuation_validation fibre_stress_validation
        state_space_validation            # the linear model of a damped pendulum against its closed form
        modal_validation                  # a stocky beam against the Timoshenko frequency equation
        controller_validation             # PID loops against the exact sampled-data closed loop
        state_feedback_validation         # the state a state feedback measures; pole placement on a pendulum
        grm_control_validation            # the GRM's joints tracked by PID torques: linear closed loop, energy
  LIBS rf_exporter rf_topology rf_model rf_solver)

# outputs read back by VTK (python3-vtk9), the Khronos glTF validator, assimp and libpng (libpng-dev)
find_package(PNG REQUIRED)
rodforge_tests(exporter_tests exporter
  FILES exporter svg_to_png export_cli skin_cli skin_binding branched_skin gltf_writer
        read_modes                        # modes.csv and mode_shapes.csv read back
        result_writer                     # the dispatcher of a run's sinks
  LIBS rf_exporter rf_topology rf_solver rf_model assimp::assimp nlohmann_json::nlohmann_json PNG::PNG
  NEEDS rodforge)

rodforge_tests(cli_tests cli
  FILES cli inspect_cli build_cli project_samples
        modal_cli                         # `solve` of a modal analysis against closed forms
        linearize_cli                     # `solve` of a linearize analysis: the .mtx files and the index
        output_folder                     # the folder lock, interruptions and an earlier run's results
        realtime_cli                      # `--realtime`: pacing, lag, SIGINT while waiting
        bad_input_catalogue               # one bad input or fault per case, as docs/errors.md lists them
  LIBS rf_cli rf_importer rf_topology assimp::assimp nlohmann_json::nlohmann_json
  NEEDS rodforge)

# study files, criteria from a run's files, and `rodforge study` with real worker processes and a real Slurm
rodforge_tests(study_tests study
  FILES read_study evaluate_criteria study_report study_cli
        slurm_study                       # --executor slurm on a real cluster (tests/study/slurm_cluster.sh)
  LIBS rf_study nlohmann_json::nlohmann_json Eigen3::Eigen
  NEEDS rodforge)

# the library API (include/rodforge/simulation.hpp): stepping against the CLI's runs, inputs against the physics
rodforge_tests(simulation_tests simulation FILES simulation analysis document LIBS rodforge::simulation NEEDS rodforge)

# the installed CMake package: the tree installed into a fresh prefix, samples/library built against it and run.
# Not in the sanitizer tree, whose library a program built without the sanitizers cannot load.
if(NOT RODFORGE_SANITIZE)
  add_test(NAME simulation.installed_package
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simulation/installed_package_test.sh ${CMAKE_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR})
endif()

# the Python module, by Debian's /usr/bin/python3 and pytest, against the CLI's runs
if(TARGET rf_python)
  add_test(NAME python.rodforge_module
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_rodforge_module.py)
  set(python_test_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python;RODFORGE_EXE=$<TARGET_FILE:rodforge>;RODFORGE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(RODFORGE_SANITIZE)
    # An instrumented module in an uninstrumented interpreter: ASan's runtime must be loaded first, and libstdc++
    # with it, or ASan finds no __cxa_throw to intercept and aborts at the module's first exception. CPython keeps
    # its interned objects to the end, which LeakSanitizer would report as leaks of the interpreter's.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_runtime
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so.6 OUTPUT_VARIABLE cxx_runtime
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_test_env "LD_PRELOAD=${asan_runtime}:${cxx_runtime}"
         "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1" "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  endif()
  set_tests_properties(python.rodforge_module PROPERTIES ENVIRONMENT "${python_test_env}")
endif()
