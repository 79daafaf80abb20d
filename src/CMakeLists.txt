# One library per concept folder; the dependency arrows point one way:
#   geometry (plain descriptions, header-only) <- formation, control (pure math), json (reading
#   files), physics (Bullet), render <- experiment <- models <- sensing (what each robot
#   perceives) <- sim (the model, the state and the step) <- run (outputs, frames, video) <- sweep, view <- cli. The physics layer knows nothing of
#   experiments, files or control; the step knows nothing of files or pictures.
#   tests/layering/ checks these arrows on the includes.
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
polyform_module(physics PUBLIC Eigen3::Eigen PkgConfig::BULLET)
polyform_module(experiment PUBLIC polyform_json polyform_formation polyform_control polyform_physics)
polyform_module(metrics PUBLIC Eigen3::Eigen)
polyform_module(render PUBLIC Eigen3::Eigen PRIVATE PkgConfig::OSMESA PkgConfig::PNG PkgConfig::FREETYPE)
polyform_module(models PUBLIC polyform_experiment polyform_physics)
polyform_module(sensing PUBLIC polyform_models)
polyform_module(sim PUBLIC polyform_models polyform_metrics polyform_sensing)
polyform_module(run PUBLIC polyform_sim PRIVATE polyform_render)
polyform_module(sweep PUBLIC polyform_run)

# The pages of `polyform view`: esbuild bundles web/src/ with its npm libraries (web/package.json,
# pinned by web/package-lock.json) and web/embed.mjs compiles the bundles into polyform_view.
set(web_dir "${PROJECT_SOURCE_DIR}/web")
find_program(POLYFORM_NODE node)
if(NOT POLYFORM_NODE)
  message(FATAL_ERROR "node (Node.js) not found: it builds the pages of polyform view. Run scripts/install-deps.sh")
endif()
if(NOT EXISTS "${web_dir}/node_modules/esbuild/package.json" OR NOT EXISTS "${web_dir}/node_modules/uplot/package.json")
  message(FATAL_ERROR "web/node_modules is missing: the pages of polyform view are built from its npm packages. "
    "Run scripts/install-deps.sh (or: npm ci --prefix web)")
endif()
file(GLOB web_sources CONFIGURE_DEPENDS "${web_dir}/src/*")
set(bundle_dir "${CMAKE_CURRENT_BINARY_DIR}/web")
set(esbuild "${web_dir}/node_modules/esbuild/bin/esbuild")
set(esbuild_flags --bundle --minify --format=iife --target=chrome100 --log-level=warning)
add_custom_command(
  OUTPUT "${bundle_dir}/run.js" "${bundle_dir}/run.css" "${bundle_dir}/sweep.js" "${bundle_dir}/sweep.css"
  COMMAND "${esbuild}" src/run.js ${esbuild_flags} "--outfile=${bundle_dir}/run.js"
  COMMAND "${esbuild}" src/sweep.js ${esbuild_flags} "--outfile=${bundle_dir}/sweep.js"
  DEPENDS ${web_sources} "${web_dir}/package-lock.json"
  WORKING_DIRECTORY "${web_dir}"
  COMMENT "Bundling the pages of polyform view (esbuild)"
  VERBATIM)
add_custom_command(
  OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/view_bundle.cpp"
  COMMAND "${POLYFORM_NODE}" "${web_dir}/embed.mjs" "${CMAKE_CURRENT_BINARY_DIR}/view_bundle.cpp"
    "${bundle_dir}/run.js" "${bundle_dir}/run.css" "${bundle_dir}/sweep.js" "${bundle_dir}/sweep.css"
  DEPENDS "${web_dir}/embed.mjs" "${bundle_dir}/run.js" "${bundle_dir}/run.css" "${bundle_dir}/sweep.js"
    "${bundle_dir}/sweep.css"
  COMMENT "Embedding the pages of polyform view"
  VERBATIM)
polyform_module(view PUBLIC polyform_run PRIVATE polyform_render)  # the frames' palette and sizes
target_sources(polyform_view PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/view_bundle.cpp")

add_executable(polyform cli/main.cpp cli/sweep_command.cpp cli/view_command.cpp)
target_sources(polyform PRIVATE cli/gains_command.cpp cli/new_command.cpp cli/run_summary.cpp cli/stop_signals.cpp)
target_link_libraries(polyform PRIVATE polyform_run polyform_sweep polyform_view polyform_warnings)
target_compile_definitions(polyform PRIVATE POLYFORM_VERSION="${PROJECT_VERSION}" POLYFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(polyform PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
