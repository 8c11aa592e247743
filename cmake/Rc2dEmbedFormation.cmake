# SPDX-License-Identifier: MIT
# Compiles config/formation.toml into a header, so the built-in formation is the shipped file
# itself (one source of truth). Sets RC2D_GENERATED_INCLUDE_DIR; reconfigures when it changes.
set(RC2D_GENERATED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/generated)
set(_rc2d_formation ${PROJECT_SOURCE_DIR}/config/formation.toml)
set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_rc2d_formation})
file(READ ${_rc2d_formation} RC2D_FORMATION_TOML)
file(CONFIGURE OUTPUT ${RC2D_GENERATED_INCLUDE_DIR}/team/formation_default.h
     CONTENT "// Generated from config/formation.toml by cmake/Rc2dEmbedFormation.cmake; do not edit.
#pragma once
#include <string_view>
namespace rc2d::team {
inline constexpr std::string_view kDefaultFormationToml = R\"rc2dtoml(@RC2D_FORMATION_TOML@)rc2dtoml\";
}
" @ONLY)
