# The data layer: the SQLite results store and the readers of data files. Depends on the solver only.
find_package(SQLite3 REQUIRED)  # libsqlite3-dev
find_package(GSL REQUIRED)      # libgsl-dev: the ensembles' statistics
add_library(suffosion_data STATIC store/results_store.cpp analysis/sinkhole_analysis.cpp analysis/ensemble.cpp
  analysis/regime_map.cpp lab/lab_results.cpp study/run_lifecycle.cpp study/sinkhole_study.cpp)
target_include_directories(suffosion_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(suffosion_data PUBLIC suffosion_solver SQLite::SQLite3 Threads::Threads PRIVATE GSL::gsl suffosion_warnings)
