# rf_common: the vocabulary every stage may include (Eigen only).
add_library(rf_common csv_row.cpp diagnostics.cpp format_number.cpp item_names.cpp regular_file.cpp utf8.cpp
                      load_module.cpp)
target_include_directories(rf_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rf_common PUBLIC Eigen3::Eigen PRIVATE ${CMAKE_DL_LIBS})
rodforge_warnings(rf_common)

# LeakSanitizer's suppressions, linked as an object into every program (see the file)
add_library(rf_leak_suppressions OBJECT leak_suppressions.cpp)
