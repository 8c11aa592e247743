# SPDX-License-Identifier: MIT
# rc2d_add_layer(DIR): add a layer folder if it has been started (has a CMakeLists.txt).
function(rc2d_add_layer dir)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endfunction()

# rc2d_library(NAME SOURCES ... [PUBLIC_LINK ...] [PRIVATE_LINK ...])
# One static library per layer, named rc2d_<NAME> with the alias rc2d::<NAME>. Include paths
# are rooted at the repository top, so headers are included as "worldmodel/physics/step.h".
function(rc2d_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  if(ARG_SOURCES)
    add_library(rc2d_${name} STATIC ${ARG_SOURCES})
    target_include_directories(rc2d_${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(rc2d_${name} PUBLIC ${ARG_PUBLIC_LINK} PRIVATE ${ARG_PRIVATE_LINK}
                          rc2d::warnings rc2d::sanitize)
  else()
    add_library(rc2d_${name} INTERFACE)
    target_include_directories(rc2d_${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(rc2d_${name} INTERFACE ${ARG_PUBLIC_LINK})
  endif()
  add_library(rc2d::${name} ALIAS rc2d_${name})
endfunction()
