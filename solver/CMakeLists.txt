# The solver library: lattice units, lattice Boltzmann, scenes, outputs. It knows nothing of SQLite,
# NLopt or reports (architecture.md).
# The lattice reads no errno after a math function: without it, the square root of the Smagorinsky viscosity
# (lbm/trt.hpp) is one instruction and the sweep still vectorises (8x faster with C_s > 0). Only there: the
# grains' arithmetic, and so the shipped virtual labs made with it, stay as they were.
set_source_files_properties(lbm/lattice.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
add_library(suffosion_solver STATIC
  core/error.cpp
  core/checkpoint.cpp
  units/unit_system.cpp
  lbm/lattice.cpp
  lbm/reference_kernel.cpp
  dem/neighbours.cpp
  dem/system.cpp
  dem/stress.cpp
  coupling/coupler.cpp
  scene/toml_reader.cpp
  scene/scene_keys.cpp
  scene/fluid_scene.cpp
  scene/packing.cpp
  io/vtk_writer.cpp
  io/png_writer.cpp
  io/colormap.cpp
  io/plot.cpp
  io/grain_output.cpp
  analysis/profiles.cpp
  analysis/erosion.cpp
  analysis/groups.cpp
  sim/fluid_run.cpp
  sim/sinkhole_model.cpp
  sim/sinkhole_run.cpp
  scene/sinkhole_scene.cpp
  verify/lbm_cases.cpp
  verify/dem_cases.cpp
  verify/coupling_cases.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenes.cpp
)
target_include_directories(suffosion_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(suffosion_solver
  PUBLIC OpenMP::OpenMP_CXX suffosion_codegen
  PUBLIC tomlplusplus::tomlplusplus
  PRIVATE suffosion_warnings PNG::PNG)
target_compile_definitions(suffosion_solver PRIVATE SUFFOSION_VERSION="${SUFFOSION_GIT_VERSION}")

# The demo scene is compiled in, so that the main job runs on embedded defaults.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/scenes/demo_fluid.toml)
file(READ ${PROJECT_SOURCE_DIR}/data/scenes/demo_fluid.toml DEMO_FLUID_TOML)
configure_file(scene/embedded_scenes.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenes.cpp @ONLY)
