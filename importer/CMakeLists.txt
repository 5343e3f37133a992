# rf_importer: CAD and mesh files in, parts with mass properties out. Depends on rf_common only;
# assimp, OpenCASCADE and urdfdom stay private, each confined to one translation unit (read_*.cpp).
add_library(rf_importer
  import_assembly.cpp
  mass_properties.cpp
  union_mass_properties.cpp
  primitive_meshes.cpp
  check_ply.cpp
  read_in_child.cpp
  read_assimp.cpp
  read_binary_stl.cpp
  read_urdf.cpp
  step_module.cpp
  repair_mesh.cpp)
target_link_libraries(rf_importer PUBLIC rf_common PRIVATE assimp::assimp urdfdom::urdfdom_model ${CMAKE_DL_LIBS})
target_include_directories(rf_importer SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
rodforge_warnings(rf_importer)

if(OpenCASCADE_FOUND AND RODFORGE_REUSE_HEAVY_UNITS_FROM)
  set(step_module "${RODFORGE_REUSE_HEAVY_UNITS_FROM}/importer/librodforge_step.so")
  if(NOT EXISTS "${step_module}")
    message(FATAL_ERROR "RODFORGE_REUSE_HEAVY_UNITS_FROM: ${step_module} is missing; build that tree first")
  endif()
  target_compile_definitions(rf_importer PRIVATE RODFORGE_STEP_MODULE_PATH="${step_module}"
                                                 RODFORGE_STEP_MODULE_NAME="librodforge_step.so")
  message(STATUS "rf_importer: STEP through ${step_module} (not sanitized)")
elseif(OpenCASCADE_FOUND)
  # read_step.cpp is the only translation unit that sees OpenCASCADE; it is a module loaded on demand
  # (importer/step_module.cpp) so that only runs reading STEP pay for loading OpenCASCADE's libraries.
  add_library(rf_step_module MODULE read_step.cpp)
  target_compile_definitions(rf_step_module PRIVATE RODFORGE_HAVE_OCCT=1)
  target_include_directories(rf_step_module SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(rf_step_module PRIVATE rf_common TKXDESTEP TKXCAF TKLCAF TKCAF TKSTEP TKXSBase TKMesh
                                               TKBO TKTopAlgo TKBRep TKG3d TKMath TKernel)
  set_target_properties(rf_step_module PROPERTIES PREFIX "lib" OUTPUT_NAME "rodforge_step")
  rodforge_warnings(rf_step_module)
  add_dependencies(rf_importer rf_step_module)
  target_compile_definitions(rf_importer PRIVATE
    RODFORGE_STEP_MODULE_PATH="$<TARGET_FILE:rf_step_module>"
    RODFORGE_STEP_MODULE_NAME="$<TARGET_FILE_NAME:rf_step_module>")
  message(STATUS "rf_importer: STEP through OpenCASCADE ${OpenCASCADE_VERSION}")
else()
  message(STATUS "rf_importer: OpenCASCADE not found; STEP files will be rejected with a message")
endif()

if(OpenCASCADE_FOUND)
  # The generator of samples/import/gripper.step and gripper.glb (the second and last OpenCASCADE unit).
  add_executable(rf_make_sample_step ${PROJECT_SOURCE_DIR}/samples/import/make_sample_step.cpp)
  target_include_directories(rf_make_sample_step SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(rf_make_sample_step PRIVATE TKRWMesh TKXDESTEP TKXCAF TKLCAF TKCAF TKSTEP TKXSBase TKMesh
                                                    TKBO TKPrim TKTopAlgo TKBRep TKG3d TKMath TKernel)
  set_target_properties(rf_make_sample_step PROPERTIES EXCLUDE_FROM_ALL ON)
endif()
