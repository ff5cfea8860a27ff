# The configure-time layering check must refuse a core that reaches Qt Gui, and accept a clean one.
foreach(case clean violation)
  if(case STREQUAL "violation")
    set(violate ON)
    set(expect "Layering violation: target 'core' links 'Qt6::Gui'")
  else()
    set(violate OFF)
    set(expect "layering fixture: core is clean")
  endif()
  add_test(NAME layering-check-${case}
           COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/layering
                   -B ${CMAKE_BINARY_DIR}/test-tmp/layering-${case} -DVIOLATE=${violate}
                   -DRETRACE_CMAKE_DIR=${PROJECT_SOURCE_DIR}/cmake)
  set_tests_properties(layering-check-${case} PROPERTIES
    LABELS unit TIMEOUT 60 PASS_REGULAR_EXPRESSION "${expect}")
endforeach()

# The configure-time source-list check must name a file in no list and a listed file that is gone.
foreach(case clean forgotten missing)
  if(case STREQUAL "forgotten")
    set(expect "lib/sub/Beta.cpp: in no source list: add it to lib/CMakeLists.txt")
  elseif(case STREQUAL "missing")
    set(expect "lib/sub/Gone.cpp: listed in lib/CMakeLists.txt .*no such file")
  else()
    set(expect "source-list fixture: every file is listed")
  endif()
  add_test(NAME source-list-check-${case}
           COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/sources
                   -B ${CMAKE_BINARY_DIR}/test-tmp/source-list-${case} -DCASE=${case}
                   -DRETRACE_CMAKE_DIR=${PROJECT_SOURCE_DIR}/cmake)
  set_tests_properties(source-list-check-${case} PROPERTIES
    LABELS unit TIMEOUT 60 PASS_REGULAR_EXPRESSION "${expect}")
endforeach()
