# Warning set of architecture.md; -Werror only where asked (CI sets SUFFOSION_WERROR=ON).
add_library(suffosion_warnings INTERFACE)
target_compile_options(suffosion_warnings INTERFACE -Wall -Wextra -Wshadow -Wconversion -Wpedantic)
if(SUFFOSION_WERROR)
  target_compile_options(suffosion_warnings INTERFACE -Werror)
endif()

# Code-generation flags shared by every target of ours.
add_library(suffosion_codegen INTERFACE)
if(SUFFOSION_NATIVE)
  target_compile_options(suffosion_codegen INTERFACE -march=native)
endif()
