# rodforge::simulation: the library API (include/rodforge/simulation.hpp, analysis.hpp, document.hpp) over every stage;
# a shared library, so that a program linking it needs none of the stages' static libraries or their dependencies.
add_library(rf_simulation SHARED simulation.cpp analysis.cpp document.cpp document_yaml.cpp)
add_library(rodforge::simulation ALIAS rf_simulation)
set_target_properties(rf_simulation PROPERTIES OUTPUT_NAME rodforge_simulation EXPORT_NAME simulation
                                               VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(rf_simulation PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rf_simulation PRIVATE rf_cli)
target_compile_features(rf_simulation PUBLIC cxx_std_17)
rodforge_warnings(rf_simulation)

# An installed CMake package: find_package(rodforge) gives rodforge::simulation (samples/library/).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS rf_simulation EXPORT rodforgeTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The PNG plots' renderer (exporter/png_module.cpp), found next to the library.
install(TARGETS rf_png_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${PROJECT_SOURCE_DIR}/include/rodforge/simulation.hpp ${PROJECT_SOURCE_DIR}/include/rodforge/analysis.hpp
              ${PROJECT_SOURCE_DIR}/include/rodforge/document.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rodforge)
install(EXPORT rodforgeTargets NAMESPACE rodforge:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rodforge)
configure_package_config_file(rodforgeConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/rodforgeConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rodforge)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rodforgeConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rodforgeConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/rodforgeConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rodforge)
