file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(src ${bench_sources})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  # render_bench measures the render library alone; the others run the simulation.
  if(stem STREQUAL "render_bench")
    target_link_libraries(${stem} PRIVATE polyform_render benchmark::benchmark polyform_warnings)
  else()
    target_link_libraries(${stem} PRIVATE polyform_run benchmark::benchmark polyform_warnings)
  endif()
  target_compile_definitions(${stem} PRIVATE POLYFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${stem} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bench")
endforeach()

# Not a benchmark of time: the physics settings' accuracy against a converged reference.
add_executable(fidelity fidelity.cpp)
target_link_libraries(fidelity PRIVATE polyform_sim polyform_warnings)
target_include_directories(fidelity PRIVATE "${PROJECT_SOURCE_DIR}/tests")  # support/manoeuvres.hpp, shared with the tests
target_compile_definitions(fidelity PRIVATE POLYFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(fidelity PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bench")
