# Calibration (issue 6): simulated lab tests on DEM-only samples, and (to come) the NLopt loop that fits the
# bond strength to lab results (NLopt). Depends on the solver and the data layer.
find_package(NLopt CONFIG REQUIRED)  # libnlopt-cxx-dev (its C library; nlopt.hpp wraps it)
add_library(suffosion_calibration STATIC traction_test.cpp calibrate.cpp)
target_include_directories(suffosion_calibration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(suffosion_calibration PUBLIC suffosion_solver suffosion_data PRIVATE ${NLOPT_LIBRARIES} suffosion_warnings)
