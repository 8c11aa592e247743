# SPDX-License-Identifier: MIT
rc2d_test(test_udp_client LABEL net SOURCES udp_client_test.cpp LIBS rc2d::udp)
rc2d_test(test_player_loopback LABEL net SOURCES player_loopback_test.cpp LIBS rc2d::agent)
