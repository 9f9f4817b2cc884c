# Benchmarks: programs that print throughput and its fraction of this machine's limit (not tests).
foreach(bench bench_lbm bench_dem bench_coupled)
  add_executable(${bench} ${bench}.cpp bandwidth.cpp)
  suffosion_program_includes(${bench} FOLDERS bench USES suffosion_solver)
  target_link_libraries(${bench} PRIVATE suffosion_warnings)
endforeach()
