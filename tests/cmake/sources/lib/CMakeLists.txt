set(sources
  Alpha.cpp
  Alpha.h
)
if(NOT CASE STREQUAL "forgotten")
  list(APPEND sources sub/Beta.cpp)
endif()
if(CASE STREQUAL "missing")
  list(APPEND sources sub/Gone.cpp)
endif()
# A custom target carries a SOURCES list without a compiler (the fixture has no languages).
add_custom_target(fixture_lib SOURCES ${sources})
