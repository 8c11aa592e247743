# SPDX-License-Identifier: MIT
# The composition root. Library code of the agent (cycle loop, team adapter, logging) goes into
# rc2d_agent; every `rc2d <subcommand>` lives in commands/<name>_command.cpp and registers
# itself, so adding a subcommand never touches a shared file. The command sources are compiled
# straight into the executable (not a static library) so their registrations are never dropped.
set(RC2D_AGENT_LINK rc2d::params rc2d::physics spdlog::spdlog fmt::fmt CLI11::CLI11
    nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus Threads::Threads)
foreach(layer pitch protocol udp worldmodel trace valuefn skills team learning replay rig)
  if(TARGET rc2d::${layer})
    list(APPEND RC2D_AGENT_LINK rc2d::${layer})
  endif()
endforeach()

file(GLOB RC2D_AGENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
rc2d_library(agent SOURCES ${RC2D_AGENT_SOURCES} PUBLIC_LINK ${RC2D_AGENT_LINK})
# The team adapter's default formation (config/) when the working directory is not the repository.
target_compile_definitions(rc2d_agent PRIVATE RC2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB RC2D_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(rc2d ${RC2D_COMMAND_SOURCES})
target_link_libraries(rc2d PRIVATE rc2d::agent rc2d::warnings rc2d::sanitize)
target_compile_definitions(rc2d PRIVATE RC2D_VERSION="${PROJECT_VERSION}"
                           RC2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
