# rodforge: the command-line program; depends on every stage, nothing depends on it.
add_library(rf_cli run_solve.cpp)
target_link_libraries(rf_cli PUBLIC rf_topology rf_exporter rf_solver)
rodforge_warnings(rf_cli)

add_executable(rodforge main.cpp)
target_compile_definitions(rodforge PRIVATE RODFORGE_VERSION="${PROJECT_VERSION}")
target_link_libraries(rodforge PRIVATE rf_cli CLI11::CLI11 rf_leak_suppressions)
rodforge_warnings(rodforge)
# `inspect` subcommand (importer)
target_sources(rf_cli PRIVATE run_inspect.cpp)
target_link_libraries(rf_cli PUBLIC rf_importer nlohmann_json::nlohmann_json)
# `export` subcommand (exporter)
target_sources(rf_cli PRIVATE run_export.cpp)
target_link_libraries(rf_cli PRIVATE nlohmann_json::nlohmann_json)
# `plot` subcommand: result tables of several runs against each other
target_sources(rf_cli PRIVATE run_plot.cpp)
# `build` subcommand (topology)
target_sources(rf_cli PRIVATE run_build.cpp)
# `build PROJECT.yaml` and `run` (tagging)
target_sources(rf_cli PRIVATE run_project.cpp)
target_link_libraries(rf_cli PUBLIC rf_tagging)
# CAD surfaces of the model file bound for `solve`
target_sources(rf_cli PRIVATE bind_surfaces.cpp write_part_surface.cpp)
# the output folder's lock and an earlier run's results; SIGINT and SIGTERM during a solve
target_sources(rf_cli PRIVATE output_folder.cpp interrupt.cpp)
# --realtime: a dynamic solve paced to the wall clock
target_sources(rf_cli PRIVATE realtime_pacer.cpp)
# size limits checked before a run starts
target_sources(rf_cli PRIVATE run_size_check.cpp)
# `study` subcommand: designs run by a pool of worker processes, criteria evaluated (study)
target_sources(rf_cli PRIVATE run_study.cpp design_pool.cpp design_outcome.cpp slurm_executor.cpp)
target_link_libraries(rf_cli PUBLIC rf_study)
