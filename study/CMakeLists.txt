# rf_study: study files (designs of one project and criteria on their results, docs/studies.md), the
# criteria evaluated from a run's files, and the study's tables. Runs nothing itself: cli/run_study.cpp
# runs the designs.
add_library(rf_study
  study_keys.cpp
  read_study.cpp
  make_designs.cpp
  evaluate_criteria.cpp
  study_results.cpp
  study_report.cpp
)
target_link_libraries(rf_study PUBLIC rf_model rf_common yaml-cpp PRIVATE rf_tagging rf_exporter muparser::muparser nlohmann_json::nlohmann_json)
rodforge_warnings(rf_study)
