# libFuzzer targets (clang only: -DSUFFOSION_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++): the readers of every
# input a user or a script gives, under ASan and UBSan. `fuzz/run.sh BUILD SECONDS` runs each on a seed
# corpus made from data/ (.ci/run gives each a minute).
foreach(target fuzz_scene fuzz_site fuzz_tables fuzz_checkpoint)
  add_executable(${target} ${target}.cpp)
  suffosion_program_includes(${target} FOLDERS fuzz
                             USES suffosion_solver suffosion_data suffosion_calibration suffosion_hazard)
  target_link_libraries(${target} PRIVATE suffosion_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE SUFFOSION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
