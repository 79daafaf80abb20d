# One library per concept folder; the dependency arrows point one way:
#   formation, control (pure math), json (reading files) <- experiment, physics, render <- models <- sim
#   <- sweep <- cli. The physics layer knows nothing of experiments: models builds its specs.
function(polyform_module name)
  cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  add_library(polyform_${name} STATIC ${sources})
  target_include_directories(polyform_${name} PUBLIC "${PROJECT_SOURCE_DIR}/include")
  target_link_libraries(polyform_${name} PUBLIC ${ARG_PUBLIC} PRIVATE polyform_warnings ${ARG_PRIVATE})
  target_compile_definitions(polyform_${name} PRIVATE POLYFORM_ASSET_DIR="${POLYFORM_ASSET_DIR}")
endfunction()

polyform_module(formation PUBLIC Eigen3::Eigen)
polyform_module(control PUBLIC Eigen3::Eigen)
polyform_module(json PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
polyform_module(experiment PUBLIC polyform_json polyform_formation polyform_control)
polyform_module(metrics PUBLIC Eigen3::Eigen)
polyform_module(physics PUBLIC polyform_json polyform_control PkgConfig::BULLET)
polyform_module(render PUBLIC Eigen3::Eigen PRIVATE PkgConfig::OSMESA PkgConfig::PNG PkgConfig::FREETYPE)
polyform_module(models PUBLIC polyform_experiment polyform_physics)
polyform_module(sim PUBLIC polyform_models polyform_metrics polyform_render)
polyform_module(sweep PUBLIC polyform_sim)

add_executable(polyform cli/main.cpp cli/sweep_command.cpp)
target_sources(polyform PRIVATE cli/gains_command.cpp cli/new_command.cpp cli/run_summary.cpp cli/stop_signals.cpp)
target_link_libraries(polyform PRIVATE polyform_sim polyform_sweep polyform_warnings)
target_compile_definitions(polyform PRIVATE POLYFORM_VERSION="${PROJECT_VERSION}" POLYFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(polyform PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
