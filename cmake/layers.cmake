# The build's layers. Each target sees only its own headers and those of the targets it links:
# its include root (build/layers/TARGET) holds links to its headers at their project paths
# (engine/model/vec2.h), so an #include of a layer it does not link fails to compile, and a call
# into one fails to link.

# A static library of FOLDER's sources (or only the files named in ONLY, or all but those in
# EXCEPT: names without the folder), linking LINKS publicly. Without sources: an INTERFACE target.
function(chipdem_add_layer target)
  cmake_parse_arguments(PARSE_ARGV 1 L "" "FOLDER" "ONLY;EXCEPT;LINKS")
  file(GLOB files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${L_FOLDER}/*.h ${PROJECT_SOURCE_DIR}/${L_FOLDER}/*.cpp)
  set(root ${CMAKE_BINARY_DIR}/layers/${target})
  file(REMOVE_RECURSE ${root})
  file(MAKE_DIRECTORY ${root}/${L_FOLDER})
  set(sources "")
  foreach(f ${files})
    get_filename_component(name ${f} NAME)
    get_filename_component(stem ${f} NAME_WE)
    if((L_ONLY AND NOT stem IN_LIST L_ONLY) OR (stem IN_LIST L_EXCEPT))
      continue()
    endif()
    if(name MATCHES "\\.h$")
      file(CREATE_LINK ${f} ${root}/${L_FOLDER}/${name} SYMBOLIC)
    else()
      list(APPEND sources ${f})
    endif()
  endforeach()
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${root})
    target_link_libraries(${target} PUBLIC ${L_LINKS})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${root})
    target_link_libraries(${target} INTERFACE ${L_LINKS})
  endif()
endfunction()

# Gives TARGET an include root (SCOPE: PUBLIC, PRIVATE or INTERFACE) holding a link to each
# FOLDER whole: for the targets outside the engine (cli/, render/, studies/, app/, tests/).
function(chipdem_include_folders target scope)
  set(root ${CMAKE_BINARY_DIR}/layers/${target})
  file(REMOVE_RECURSE ${root})
  foreach(folder ${ARGN})
    get_filename_component(parent ${root}/${folder} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
  endforeach()
  target_include_directories(${target} ${scope} ${root})
endfunction()
