# Calibration: simulated lab tests on DEM-only samples and the NLopt loop that fits the bond strength to lab
# results. Depends on the solver and the data layer (cmake/layers.cmake).
suffosion_module(suffosion_calibration FOLDER calibration
  SOURCES lab_sample.cpp traction_test.cpp shear_test.cpp lab_test_scene.cpp calibrate.cpp
  USES suffosion_lab suffosion_scene)
target_link_libraries(suffosion_calibration PRIVATE ${NLOPT_LIBRARIES} GSL::gsl)
