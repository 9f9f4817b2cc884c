# The code version stored with every run: git describe when the tree is a checkout, else the project version.
find_package(Git QUIET)
set(SUFFOSION_GIT_VERSION "${PROJECT_VERSION}")
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" describe --always --dirty --tags
                  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                  OUTPUT_VARIABLE _describe OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(_describe)
    set(SUFFOSION_GIT_VERSION "${PROJECT_VERSION}+${_describe}")
  endif()
endif()
