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
