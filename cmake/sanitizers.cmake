# Address and undefined-behaviour sanitizers for debugging runs (not for benchmarks).
if(SUFFOSION_SANITIZE)
  # Undefined behaviour stops the program (-fno-sanitize-recover), so that a test or a fuzz run fails on it.
  target_compile_options(suffosion_codegen INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
                                                     -fno-omit-frame-pointer)
  target_link_options(suffosion_codegen INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
# The fuzz build: every module instrumented for libFuzzer's coverage and sanitized; the targets in fuzz/
# link libFuzzer's main.
if(SUFFOSION_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SUFFOSION_FUZZ needs clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++ "
                        "(Debian: apt-get install clang libclang-rt-14-dev libomp-14-dev)")
  endif()
  target_compile_options(suffosion_codegen INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                     -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(suffosion_codegen INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
