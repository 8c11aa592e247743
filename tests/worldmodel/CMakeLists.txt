# SPDX-License-Identifier: MIT
rc2d_test(test_worldmodel LABEL unit
  SOURCES self_localizer_test.cpp ball_filter_test.cpp world_model_test.cpp
  LIBS rc2d::worldmodel)
rc2d_test(test_worldmodel_golden LABEL golden SOURCES real_data_test.cpp accuracy_test.cpp
  LIBS rc2d::worldmodel nlohmann_json::nlohmann_json)
