# The Python module `rodforge` (pybind11 and NumPy from Debian): build/python/rodforge*.so and its type stub
# rodforge.pyi, importable by /usr/bin/python3 with PYTHONPATH=build/python (docs/library.md).
# NO_EXTRAS: no link-time optimisation of the bindings (they forward to rodforge::simulation, where the work is;
# the LTO link was the slowest step of the module's build, under the sanitizers most of all).
pybind11_add_module(rf_python NO_EXTRAS rodforge_module.cpp)
set_target_properties(rf_python PROPERTIES OUTPUT_NAME rodforge LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(rf_python PRIVATE rodforge::simulation)
configure_file(rodforge.pyi ${CMAKE_BINARY_DIR}/python/rodforge.pyi COPYONLY)
