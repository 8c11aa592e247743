# SPDX-License-Identifier: MIT
# *_test.cpp: unit; *_determinism.cpp: determinism; *_slow.cpp: slow (not in the default run).
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB DET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_determinism.cpp)
file(GLOB SLOW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_slow.cpp)
if(UNIT_SOURCES)
  rc2d_test(test_learning LABEL unit SOURCES ${UNIT_SOURCES} LIBS rc2d::learning)
endif()
if(DET_SOURCES)
  rc2d_test(test_learning_determinism LABEL determinism SOURCES ${DET_SOURCES} LIBS rc2d::learning)
endif()
if(SLOW_SOURCES)
  rc2d_test(test_learning_slow LABEL slow SOURCES ${SLOW_SOURCES} LIBS rc2d::learning)
endif()
