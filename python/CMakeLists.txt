# The polyform Python module (pybind11), written to build/python/ so that
# PYTHONPATH=build/python python3 -c "import polyform" works from the build tree. NO_EXTRAS: no
# link-time optimisation (the module runs the same compiled code as the CLI) and no stripping.
pybind11_add_module(polyform_python NO_EXTRAS module.cpp errors_binding.cpp experiment_binding.cpp simulation_binding.cpp run_binding.cpp
                    law_binding.cpp)
target_link_libraries(polyform_python PRIVATE polyform_run polyform_warnings)
target_compile_definitions(polyform_python PRIVATE POLYFORM_VERSION="${PROJECT_VERSION}")
set_target_properties(polyform_python PROPERTIES OUTPUT_NAME polyform LIBRARY_OUTPUT_DIRECTORY
                                                 "${PROJECT_BINARY_DIR}/python")
