# The data layer: the SQLite results store, the readers of data files, the analysis of run folders and the
# study layer. Depends on the solver only (cmake/layers.cmake).
suffosion_module(suffosion_store FOLDER data/store SOURCES store/results_store.cpp
  USES suffosion_analysis suffosion_scene LIBRARIES SQLite::SQLite3 ZLIB::ZLIB Threads::Threads)
suffosion_module(suffosion_lab FOLDER data/lab SOURCES lab/lab_results.cpp USES suffosion_core)
suffosion_module(suffosion_data_analysis FOLDER data/analysis
  SOURCES analysis/sinkhole_analysis.cpp analysis/ensemble.cpp analysis/regime_map.cpp
  USES suffosion_store suffosion_io suffosion_scene)
target_link_libraries(suffosion_data_analysis PRIVATE GSL::gsl)
suffosion_module(suffosion_study FOLDER data/study SOURCES study/run_lifecycle.cpp study/sinkhole_study.cpp study/stored_reports.cpp study/folder_lock.cpp
  study/calibration_fit.cpp study/atlas_study.cpp
  USES suffosion_data_analysis suffosion_sim)

add_library(suffosion_data INTERFACE)
target_link_libraries(suffosion_data INTERFACE suffosion_study suffosion_lab)
set_target_properties(suffosion_data PROPERTIES SUFFOSION_FOLDERS "data;solver")
