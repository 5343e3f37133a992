# libFuzzer targets (RODFORGE_FUZZ=ON; needs clang: -DCMAKE_CXX_COMPILER=clang++). Run with fuzz/run-fuzz.sh.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "RODFORGE_FUZZ=ON needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
endif()
# Coverage feedback and ASan for our own code; assimp, yaml-cpp, urdfdom and muParser are the Debian binaries
# (not instrumented). The solver is left out to keep the build short: the ASan test tree checks it, and the
# model loader only fills its structures.
foreach(lib rf_common rf_importer rf_model)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
endforeach()

# rodforge_fuzzer(NAME SOURCES... LIBS libraries...)
function(rodforge_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address)
  target_link_libraries(${name} PRIVATE ${F_LIBS})
endfunction()

rodforge_fuzzer(fuzz_mesh_import SOURCES fuzz_mesh_import.cpp LIBS rf_importer)
rodforge_fuzzer(fuzz_urdf SOURCES fuzz_urdf.cpp LIBS rf_importer)
rodforge_fuzzer(fuzz_model_file SOURCES fuzz_model_file.cpp LIBS rf_model)
rodforge_fuzzer(fuzz_profile_csv SOURCES fuzz_profile_csv.cpp LIBS rf_model)
# The project file's parameters and expressions, without the stages that need CGAL (the rest of rf_tagging).
rodforge_fuzzer(fuzz_project_file SOURCES fuzz_project_file.cpp ${PROJECT_SOURCE_DIR}/tagging/parameters.cpp
                LIBS rf_model muparser::muparser yaml-cpp)
# The study file's reader, with the designs it makes and the project parameters it checks (no CGAL either).
rodforge_fuzzer(fuzz_study_file SOURCES fuzz_study_file.cpp ${PROJECT_SOURCE_DIR}/study/read_study.cpp
                ${PROJECT_SOURCE_DIR}/study/make_designs.cpp ${PROJECT_SOURCE_DIR}/study/study_keys.cpp
                ${PROJECT_SOURCE_DIR}/tagging/parameters.cpp
                LIBS rf_model muparser::muparser yaml-cpp)
target_compile_definitions(fuzz_study_file PRIVATE RODFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
