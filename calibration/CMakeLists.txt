# Calibration (issue 6): simulated lab tests on DEM-only samples, and (to come) the NLopt loop that fits the
# bond strength to lab results. Depends on the solver and the data layer.
add_library(suffosion_calibration STATIC traction_test.cpp)
target_include_directories(suffosion_calibration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(suffosion_calibration PUBLIC suffosion_solver PRIVATE suffosion_warnings)
