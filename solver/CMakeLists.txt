# The solver library: lattice units, lattice Boltzmann, scenes, outputs. It knows nothing of SQLite,
# NLopt or reports (architecture.md).
# The lattice reads no errno after a math function: without it, the square root of the Smagorinsky viscosity
# (lbm/trt.hpp) is one instruction and the sweep still vectorises (8x faster with C_s > 0). Only there: the
# grains' arithmetic, and so the shipped virtual labs made with it, stay as they were.
set_source_files_properties(lbm/lattice.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
# One library per module, each seeing only the modules it uses (cmake/layers.cmake).
suffosion_module(suffosion_core FOLDER solver/core SOURCES core/error.cpp core/checkpoint.cpp
  LIBRARIES OpenMP::OpenMP_CXX suffosion_codegen)
suffosion_module(suffosion_units FOLDER solver/units SOURCES units/unit_system.cpp USES suffosion_core)
suffosion_module(suffosion_lbm FOLDER solver/lbm SOURCES lbm/lattice.cpp lbm/reference_kernel.cpp USES suffosion_core)
suffosion_module(suffosion_dem FOLDER solver/dem SOURCES dem/neighbours.cpp dem/system.cpp dem/stress.cpp
  USES suffosion_core)
suffosion_module(suffosion_analysis FOLDER solver/analysis
  SOURCES analysis/profiles.cpp analysis/erosion.cpp analysis/groups.cpp USES suffosion_dem suffosion_units)
suffosion_module(suffosion_io FOLDER solver/io
  SOURCES io/vtk_writer.cpp io/png_writer.cpp io/picture_text.cpp io/frame_labels.cpp io/colormap.cpp io/grain_output.cpp USES suffosion_dem)
target_link_libraries(suffosion_io PRIVATE PNG::PNG)
suffosion_module(suffosion_coupling FOLDER solver/coupling SOURCES coupling/coupler.cpp USES suffosion_dem suffosion_lbm)
suffosion_module(suffosion_scene FOLDER solver/scene
  SOURCES scene/toml_reader.cpp scene/scene_keys.cpp scene/fluid_scene.cpp scene/packing.cpp scene/sinkhole_scene.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenes.cpp
  USES suffosion_dem suffosion_lbm suffosion_units LIBRARIES tomlplusplus::tomlplusplus)
suffosion_module(suffosion_sim FOLDER solver/sim SOURCES sim/fluid_run.cpp sim/progress.cpp sim/resources.cpp sim/sinkhole_model.cpp sim/sinkhole_run.cpp
  USES suffosion_analysis suffosion_coupling suffosion_io suffosion_scene)
suffosion_module(suffosion_verify FOLDER solver/verify
  SOURCES verify/lbm_cases.cpp verify/dem_cases.cpp verify/coupling_cases.cpp USES suffosion_coupling suffosion_units)

# The whole solver, for the layers above it.
add_library(suffosion_solver INTERFACE)
target_link_libraries(suffosion_solver INTERFACE suffosion_sim suffosion_verify)
set_target_properties(suffosion_solver PROPERTIES SUFFOSION_FOLDERS "solver")

# The demo scene is compiled in, so that the main job runs on embedded defaults.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/scenes/demo_fluid.toml)
file(READ ${PROJECT_SOURCE_DIR}/data/scenes/demo_fluid.toml DEMO_FLUID_TOML)
configure_file(scene/embedded_scenes.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenes.cpp @ONLY)
