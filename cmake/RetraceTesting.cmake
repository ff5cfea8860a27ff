# retrace_add_test(NAME
#                  SOURCES file...
#                  [LIBS target...]      libraries to link (never the executable)
#                  [LABELS label...]     unit | integration | gui | slow
#                  [TIMEOUT seconds]     default: 60 for unit, 300 otherwise, 900 for slow
#                  [NEEDS_APP]           the test runs the retrace executable (RETRACE_EXE)
#                  [ARGS arg...])
# Builds a Qt Test executable and registers it with CTest. Each test runs headless
# (QT_QPA_PLATFORM=offscreen) with its own temporary directory as TMPDIR, which QTemporaryDir
# and QDir::tempPath() use.
set(RETRACE_TEST_LABELS unit integration gui slow)

function(retrace_add_test name)
  cmake_parse_arguments(T "NEEDS_APP" "TIMEOUT" "SOURCES;LIBS;LABELS;ARGS" ${ARGN})
  if(NOT T_SOURCES)
    message(FATAL_ERROR "retrace_add_test(${name}): SOURCES is required")
  endif()
  if(NOT T_LABELS)
    message(FATAL_ERROR "retrace_add_test(${name}): give at least one of ${RETRACE_TEST_LABELS}")
  endif()
  foreach(label IN LISTS T_LABELS)
    if(NOT label IN_LIST RETRACE_TEST_LABELS)
      message(FATAL_ERROR "retrace_add_test(${name}): unknown label '${label}'")
    endif()
  endforeach()
  if(NOT T_TIMEOUT)
    if("slow" IN_LIST T_LABELS)
      set(T_TIMEOUT 900)
    elseif("unit" IN_LIST T_LABELS)
      set(T_TIMEOUT 60)
    else()
      set(T_TIMEOUT 300)
    endif()
  endif()

  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE retrace_test_support Qt6::Test ${T_LIBS})
  set(tmp ${CMAKE_BINARY_DIR}/test-tmp/${name})
  file(MAKE_DIRECTORY ${tmp})
  set(env
      QT_QPA_PLATFORM=offscreen
      TMPDIR=${tmp}
      RETRACE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      RETRACE_SHARED_DIR=${PROJECT_SOURCE_DIR}/../shared)
  if(T_NEEDS_APP)
    add_dependencies(${name} retrace)
    list(APPEND env RETRACE_EXE=$<TARGET_FILE:retrace>)
  endif()
  add_test(NAME ${name} COMMAND ${name} ${T_ARGS})
  set_tests_properties(${name} PROPERTIES
    LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT} ENVIRONMENT "${env}")
endfunction()
