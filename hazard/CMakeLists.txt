# Hazard: a site's regime probabilities and sinkhole diameter from the regime atlas, beside the engineering
# rules. Depends on the solver's groups and scene reader (cmake/layers.cmake); Eigen for the regression,
# GSL for the sampling, fast-cpp-csv-parser for the CSV inputs, OpenMP for the regime model's independent fits.
set(shipped_atlas "${PROJECT_BINARY_DIR}/generated/shipped_atlas.cpp")
add_custom_command(OUTPUT "${shipped_atlas}"
  COMMAND "${CMAKE_COMMAND}" -DINPUT=${PROJECT_SOURCE_DIR}/data/atlas/atlas_runs.csv -DOUTPUT=${shipped_atlas}
          -DNAMESPACE=suffosion::hazard -DFUNCTION=shipped_atlas_csv -DHEADER=hazard/shipped_atlas.hpp
          -P "${PROJECT_SOURCE_DIR}/cmake/embed_file.cmake"
  DEPENDS "${PROJECT_SOURCE_DIR}/data/atlas/atlas_runs.csv" "${PROJECT_SOURCE_DIR}/cmake/embed_file.cmake"
  COMMENT "Building the shipped atlas into the program")
suffosion_module(suffosion_hazard FOLDER hazard
  SOURCES distribution.cpp site.cpp sampling.cpp rules.cpp atlas.cpp atlas_summary.cpp district.cpp regime_model.cpp assessment.cpp "${shipped_atlas}"
  USES suffosion_analysis suffosion_scene)
target_link_libraries(suffosion_hazard PRIVATE Eigen3::Eigen GSL::gsl OpenMP::OpenMP_CXX)
# The regime model's fits run one per thread (assessment.cpp); Eigen's own threads would nest in them.
target_compile_definitions(suffosion_hazard PRIVATE EIGEN_DONT_PARALLELIZE)
