# SPDX-License-Identifier: MIT
# rc2d_add_layer(DIR): add a layer folder if it has been started (has a CMakeLists.txt).
function(rc2d_add_layer dir)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endfunction()

# rc2d_include_root(NAME DIR OUT): a private include root for one folder. Headers are included
# rooted at the repository top ("sim/physics/step.h"), but a target is never given the
# repository itself: it gets build/include/<NAME>/, which holds a single symlink <DIR> -> the
# source folder. A target therefore sees its own folder and, through PUBLIC links, the folders
# of the layers it declares; including anything else fails to compile (docs/architecture.md).
function(rc2d_include_root name dir out)
  set(root ${PROJECT_BINARY_DIR}/include/${name})
  get_filename_component(parent ${root}/${dir} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${root}/${dir} SYMBOLIC)
  set(${out} ${root} PARENT_SCOPE)
endfunction()

# rc2d_library(NAME SOURCES ... [PUBLIC_LINK ...] [PRIVATE_LINK ...])
# One static library per layer folder (the calling CMakeLists.txt's folder), named rc2d_<NAME>
# with the alias rc2d::<NAME>; its include root is rc2d_include_root's.
function(rc2d_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  file(RELATIVE_PATH dir ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  rc2d_include_root(rc2d_${name} ${dir} root)
  if(ARG_SOURCES)
    add_library(rc2d_${name} STATIC ${ARG_SOURCES})
    target_include_directories(rc2d_${name} PUBLIC ${root})
    target_link_libraries(rc2d_${name} PUBLIC ${ARG_PUBLIC_LINK} PRIVATE ${ARG_PRIVATE_LINK}
                          rc2d::warnings rc2d::sanitize)
  else()
    add_library(rc2d_${name} INTERFACE)
    target_include_directories(rc2d_${name} INTERFACE ${root})
    target_link_libraries(rc2d_${name} INTERFACE ${ARG_PUBLIC_LINK})
  endif()
  add_library(rc2d::${name} ALIAS rc2d_${name})
endfunction()
