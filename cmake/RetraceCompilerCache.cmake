# Use ccache when it is installed; a clean build on 2 cores is the slow part of the suite.
find_program(RETRACE_CCACHE ccache)
if(RETRACE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${RETRACE_CCACHE})
  message(STATUS "Retrace: compiling through ${RETRACE_CCACHE}")
endif()
