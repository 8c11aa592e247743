# SPDX-License-Identifier: MIT
# *_test.cpp: unit (pure parts); *_net.cpp: net (a scripted fake server on loopback, and the
# rc2d binary against it).
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB NET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_net.cpp)
rc2d_test(test_rig LABEL unit SOURCES ${UNIT_SOURCES} LIBS rc2d::rig)
rc2d_test(test_rig_net LABEL net SOURCES ${NET_SOURCES} fake_coach_server.cpp
          LIBS rc2d::rig Boost::boost Threads::Threads)
if(TARGET rc2d)
  add_dependencies(test_rig_net rc2d)  # the command-line tests run build/bin/rc2d
endif()
