# The code version stored with every run: `git describe --always --dirty --tags` when the tree is a checkout,
# else the project version. Written at every build, not at configure time, so that the version a run stores
# is the code that ran (build/generated/suffosion_version.hpp, rewritten only when it changes).
add_custom_target(suffosion_version_header
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DPROJECT_VERSION=${PROJECT_VERSION}"
          "-DOUT=${PROJECT_BINARY_DIR}/generated/suffosion_version.hpp" -P "${PROJECT_SOURCE_DIR}/cmake/write_version.cmake"
  BYPRODUCTS "${PROJECT_BINARY_DIR}/generated/suffosion_version.hpp"
  COMMENT "code version")
