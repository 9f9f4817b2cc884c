# Benchmarks: programs that print throughput and its fraction of this machine's limit (not tests).
foreach(bench bench_lbm bench_dem bench_coupled)
  add_executable(${bench} ${bench}.cpp bandwidth.cpp)
  suffosion_program_includes(${bench} FOLDERS bench USES suffosion_solver)
  target_link_libraries(${bench} PRIVATE suffosion_warnings)
endforeach()

# The atlas farm: the store's write rate and the speed-up over MPI ranks (it runs the program under mpirun).
add_executable(bench_farm bench_farm.cpp)
suffosion_program_includes(bench_farm FOLDERS bench USES suffosion_store)
target_link_libraries(bench_farm PRIVATE suffosion_warnings)
target_compile_definitions(bench_farm PRIVATE SUFFOSION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
