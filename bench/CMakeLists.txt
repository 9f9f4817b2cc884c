# Benchmarks: programs that print throughput and its fraction of this machine's limit (not tests).
add_executable(bench_lbm bench_lbm.cpp bandwidth.cpp)
target_link_libraries(bench_lbm PRIVATE suffosion_solver suffosion_warnings)
add_executable(bench_dem bench_dem.cpp bandwidth.cpp)
target_link_libraries(bench_dem PRIVATE suffosion_solver suffosion_warnings)
add_executable(bench_coupled bench_coupled.cpp bandwidth.cpp)
target_link_libraries(bench_coupled PRIVATE suffosion_solver suffosion_warnings)
