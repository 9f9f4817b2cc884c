# Calibration: simulated lab tests on DEM-only samples, and (to come) the NLopt loop that fits the
# bond strength to lab results (NLopt). Depends on the solver and the data layer.
find_package(NLopt CONFIG REQUIRED)  # libnlopt-cxx-dev (its C library; nlopt.hpp wraps it)
find_package(GSL REQUIRED)           # libgsl-dev: the Mohr-Coulomb fit
add_library(suffosion_calibration STATIC lab_sample.cpp traction_test.cpp shear_test.cpp lab_test_scene.cpp calibrate.cpp)
target_include_directories(suffosion_calibration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(suffosion_calibration PUBLIC suffosion_solver suffosion_data PRIVATE ${NLOPT_LIBRARIES} GSL::gsl suffosion_warnings)
