# SPDX-License-Identifier: MIT
# The include check (docs/layers.toml against every quoted include); part of the default run.
rc2d_test(test_layers LABEL unit SOURCES include_check_test.cpp layer_check.cpp
          LIBS tomlplusplus::tomlplusplus)
