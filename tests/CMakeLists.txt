include(GoogleTest)
# One test program per source folder: tests/<module>/*_test.cpp test src/<module>/.
function(polyform_test_module name)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*_test.cpp")
  if(NOT sources)
    return()
  endif()
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE ${ARGN} GTest::gtest_main polyform_warnings)
  target_include_directories(test_${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")  # tests/support/
  # The test programs' own code (assertions, JSON literals, scenario set-up) at -O1: it compiles
  # in about 0.7x the time of -O2 under the sanitizers and 0.8x of -O3 in Release, and the work
  # the tests time and measure runs in the libraries, at the build type's level. GCC keeps IEEE
  # semantics at every level (no -ffast-math, no FMA in the default target), so no result moves.
  target_compile_options(test_${name} PRIVATE $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
  target_compile_definitions(test_${name} PRIVATE
    POLYFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" POLYFORM_BINARY="$<TARGET_FILE:polyform>"
    POLYFORM_BULLET_TESTED="${POLYFORM_BULLET_TESTED}" POLYFORM_BULLET_BUILT="${POLYFORM_BULLET_BUILT}")
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

polyform_test_module(formation polyform_formation)
polyform_test_module(control polyform_control)
polyform_test_module(experiment polyform_experiment)
polyform_test_module(metrics polyform_metrics)
polyform_test_module(physics polyform_physics polyform_models)  # models: the shipped robot model file
polyform_test_module(render polyform_render)
polyform_test_module(models polyform_models)
polyform_test_module(sensing polyform_sensing)
polyform_test_module(sim polyform_run)  # the scenarios run whole experiments
polyform_test_module(run polyform_run)
polyform_test_module(cli polyform_run)
# The run summary is the command's own code (src/cli/), tested directly.
target_sources(test_cli PRIVATE "${PROJECT_SOURCE_DIR}/src/cli/run_summary.cpp")
target_include_directories(test_cli PRIVATE "${PROJECT_SOURCE_DIR}/src/cli")
polyform_test_module(sweep polyform_sweep)
polyform_test_module(view polyform_view)
polyform_test_module(layering)  # reads the sources: the modules' dependency arrows

# The pages of polyform view in headless Chromium (web/test/*.test.mjs, playwright-core and
# Debian's chromium from scripts/install-deps.sh; exit 77, reported as skipped, without chromium).
# Each makes its small runs with this build's polyform.
foreach(page run sweep)
  string(SUBSTRING ${page} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${page} 1 -1 rest)
  add_test(NAME ViewBrowser.${first}${rest} COMMAND "${POLYFORM_NODE}" "${PROJECT_SOURCE_DIR}/web/test/${page}_view.test.mjs")
  set_tests_properties(ViewBrowser.${first}${rest} PROPERTIES LABELS "view;browser" SKIP_RETURN_CODE 77 TIMEOUT 300
    ENVIRONMENT "POLYFORM_BINARY=$<TARGET_FILE:polyform>;POLYFORM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()

# The Python module's tests (pytest, tests/python/), against build/python and the polyform binary.
if(TARGET polyform_python)
  add_test(NAME python COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/python")
  set_tests_properties(python PROPERTIES LABELS python ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;POLYFORM_SOURCE_DIR=${PROJECT_SOURCE_DIR};POLYFORM_BINARY=$<TARGET_FILE:polyform>;MPLBACKEND=Agg")
endif()
