# The layers, enforced by the build (architecture: solver <- data <- {calibration, hazard} <- reports <- app).
# Every include names its module from the project root ("solver/dem/grains.hpp"). A module's sources see an
# include tree of their own, build/include/<target>/, holding links to their own folder and to the folders
# of the modules they use, and nothing else: an include of a module it does not use does not compile
# ("No such file or directory"; tests/CMakeLists.txt has a test that shows it).
#
# suffosion_module(TARGET FOLDER folder SOURCES ... [USES module targets ...] [LIBRARIES other targets ...])
#   a static library of `sources` (in `folder`, relative to the project root) that may include its own
#   folder and the folders of the modules in USES (and of theirs); LIBRARIES are linked PUBLIC.
function(suffosion_include_tree target)
  set(tree "${PROJECT_BINARY_DIR}/include/${target}")
  file(REMOVE_RECURSE "${tree}")
  # A folder inside another one listed comes with it (and a link made inside a link would land in the sources).
  set(folders ${ARGN})
  foreach(inner ${ARGN})
    foreach(outer ${ARGN})
      string(FIND "${inner}" "${outer}/" at)
      if(at EQUAL 0)
        list(REMOVE_ITEM folders "${inner}")
      endif()
    endforeach()
  endforeach()
  foreach(folder ${folders})
    get_filename_component(parent "${tree}/${folder}" DIRECTORY)
    file(MAKE_DIRECTORY "${parent}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${folder}" "${tree}/${folder}" SYMBOLIC)
  endforeach()
  target_include_directories(${target} PRIVATE "${tree}")
endfunction()

function(suffosion_module target)
  cmake_parse_arguments(PARSE_ARGV 1 M "" "FOLDER" "SOURCES;USES;LIBRARIES")
  add_library(${target} STATIC ${M_SOURCES})
  set(folders "${M_FOLDER}")
  foreach(used ${M_USES})
    get_target_property(used_folders ${used} SUFFOSION_FOLDERS)
    list(APPEND folders ${used_folders})
  endforeach()
  list(REMOVE_DUPLICATES folders)
  set_target_properties(${target} PROPERTIES SUFFOSION_FOLDERS "${folders}")
  suffosion_include_tree(${target} ${folders})
  target_link_libraries(${target} PUBLIC ${M_USES} ${M_LIBRARIES} PRIVATE suffosion_warnings)
endfunction()

# A program or test that may include the folders of the modules it links (and `extra` folders of its own).
function(suffosion_program_includes target)
  cmake_parse_arguments(PARSE_ARGV 1 P "" "" "USES;FOLDERS")
  set(folders ${P_FOLDERS})
  foreach(used ${P_USES})
    get_target_property(used_folders ${used} SUFFOSION_FOLDERS)
    list(APPEND folders ${used_folders})
  endforeach()
  list(REMOVE_DUPLICATES folders)
  suffosion_include_tree(${target} ${folders})
  target_link_libraries(${target} PRIVATE ${P_USES})
endfunction()
