# Address and undefined-behaviour sanitizers for debugging runs (not for benchmarks).
if(SUFFOSION_SANITIZE)
  target_compile_options(suffosion_codegen INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(suffosion_codegen INTERFACE -fsanitize=address,undefined)
endif()
