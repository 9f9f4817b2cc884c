# Three tiers (architecture.md rule 10), one executable each, labelled for CTest:
#   unit, regression, validation (short form); validation_long runs on demand (ctest -L long).
# The VTK read-back (tests/support/vtk_readback.hpp) runs a python3 that imports vtk (Debian's python3-vtk9,
# for Debian's /usr/bin/python3; another python3 on the PATH, such as a pyenv one, does not see it).
set(SUFFOSION_VTK_PYTHON "")
find_program(SUFFOSION_PATH_PYTHON3 python3)
foreach(candidate /usr/bin/python3 ${SUFFOSION_PATH_PYTHON3})
  if(NOT SUFFOSION_VTK_PYTHON AND EXISTS "${candidate}")
    execute_process(COMMAND "${candidate}" -c "import vtk" RESULT_VARIABLE no_vtk OUTPUT_QUIET ERROR_QUIET)
    if(no_vtk EQUAL 0)
      set(SUFFOSION_VTK_PYTHON "${candidate}")
    endif()
  endif()
endforeach()
if(NOT SUFFOSION_VTK_PYTHON)
  message(WARNING "no python3 imports vtk: the VTK read-back tests will fail (apt-get install python3-vtk9)")
endif()

# CTest runs each Catch2 test case by its name: a name with ';' is cut there (a CMake list) and one that begins
# with '-' is read as an option, and either then runs no test at all. Refused here, and `--warn NoTests`
# below makes a name that matches nothing fail instead of passing empty.
function(suffosion_test_tier name label)
  foreach(source ${ARGN})
    file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/${source}" cases REGEX "TEST_CASE\\(\"")
    foreach(case IN LISTS cases)
      if(case MATCHES "TEST_CASE\\(\"-" OR case MATCHES "TEST_CASE\\(\"[^\"]*;")
        message(FATAL_ERROR "${source}: a test name with ';' or a leading '-' would run no test under CTest: ${case}")
      endif()
    endforeach()
  endforeach()
  add_executable(${name} ${ARGN} main.cpp)
  suffosion_program_includes(${name} FOLDERS tests
                             USES suffosion_solver suffosion_data suffosion_calibration suffosion_hazard suffosion_reports)
  target_link_libraries(${name} PRIVATE suffosion_warnings Catch2::Catch2)
  target_compile_definitions(${name} PRIVATE SUFFOSION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SUFFOSION_BINARY="$<TARGET_FILE:suffosion>"
                                             SUFFOSION_VTK_PYTHON="${SUFFOSION_VTK_PYTHON}")
  add_dependencies(${name} suffosion)
  if(MPI_CXX_FOUND)  # the farm's test runs the program under mpirun
    target_compile_definitions(${name} PRIVATE SUFFOSION_WITH_MPI)
  endif()
endfunction()

suffosion_test_tier(tests_unit unit
  unit/test_units.cpp
  unit/test_toml_reader.cpp
  unit/test_lattice.cpp
  unit/test_io.cpp
  unit/test_dem_laws.cpp
  unit/test_dem_output.cpp
  unit/test_sinkhole_scene.cpp
  unit/test_results_store.cpp
  unit/test_erosion_analysis.cpp
  unit/test_groups.cpp
  unit/test_run_lifecycle.cpp
  unit/test_calibration_fit.cpp
  unit/test_atlas_study.cpp
  unit/test_plot.cpp
  unit/test_case_table.cpp
  unit/test_coupler.cpp
  unit/test_lab_results.cpp
  unit/test_lab_test_scene.cpp
  unit/test_calibration_loop.cpp
  unit/test_hazard_rules.cpp
  unit/test_site.cpp
  unit/test_assessment.cpp
  unit/test_resources.cpp
  unit/test_input_fuzz.cpp)
catch_discover_tests(tests_unit TEST_PREFIX "unit: " EXTRA_ARGS --warn NoTests PROPERTIES LABELS unit)

suffosion_test_tier(tests_regression regression
  regression/test_extreme_cases.cpp
  regression/test_fluid_run.cpp
  regression/test_cli.cpp
  regression/test_dem_system.cpp
  regression/test_sinkhole_run.cpp
  regression/test_assess.cpp)
catch_discover_tests(tests_regression TEST_PREFIX "regression: " EXTRA_ARGS --warn NoTests PROPERTIES LABELS regression)

suffosion_test_tier(tests_validation validation
  validation/test_lbm_validation.cpp
  validation/test_dem_validation.cpp
  validation/test_coupling_validation.cpp
  validation/test_traction.cpp
  validation/test_shear.cpp)
catch_discover_tests(tests_validation TEST_SPEC "~[long]" TEST_PREFIX "validation: " EXTRA_ARGS --warn NoTests
                     PROPERTIES LABELS validation)
catch_discover_tests(tests_validation TEST_SPEC "[long]" TEST_PREFIX "validation long: " EXTRA_ARGS --warn NoTests
                     PROPERTIES LABELS long)

# The layer rule, shown (cmake/layers.cmake): a file compiled with the grains' include tree that includes
# the fluid's lattice does not compile, and one that includes the grains' and the core's headers does.
foreach(probe dem_includes_lattice dem_includes_core)
  add_library(layer_probe_${probe} OBJECT EXCLUDE_FROM_ALL layers/${probe}.cpp)
  target_include_directories(layer_probe_${probe} PRIVATE "${PROJECT_BINARY_DIR}/include/suffosion_dem")
  target_link_libraries(layer_probe_${probe} PRIVATE suffosion_codegen)
endforeach()
add_test(NAME "unit: the layer rule: the grains' module cannot include the fluid's lattice"
         COMMAND ${CMAKE_COMMAND} --build "${PROJECT_BINARY_DIR}" --target layer_probe_dem_includes_lattice)
set_tests_properties("unit: the layer rule: the grains' module cannot include the fluid's lattice" PROPERTIES
                     LABELS unit RESOURCE_LOCK build_tree
                     PASS_REGULAR_EXPRESSION "solver/lbm/lattice.hpp: No such file or directory")
add_test(NAME "unit: the layer rule: the grains' module includes its own and the core's headers"
         COMMAND ${CMAKE_COMMAND} --build "${PROJECT_BINARY_DIR}" --target layer_probe_dem_includes_core)
set_tests_properties("unit: the layer rule: the grains' module includes its own and the core's headers" PROPERTIES
                     LABELS unit RESOURCE_LOCK build_tree)
