# retrace_add_test(NAME
#                  SOURCES file...
#                  [LIBS target...]      libraries to link (never the executable)
#                  [LABELS label...]     unit | integration | gui | slow
#                  [TIMEOUT seconds]     default: 60 for unit, 300 otherwise, 900 for slow
#                  [NEEDS_APP]           the test runs the retrace executable (RETRACE_EXE)
#                  [USES_ARENA_ROUTE]    the test copies the homing-arena route taught once for the
#                                        suite (fixture arena_route, $RETRACE_ARENA_ROUTE;
#                                        tests/support/ArenaRoute.h)
#                  [USES_ROUTES name...] likewise for the other routes taught once for the suite
#                                        (retrace_add_route_fixture below: arena-qvn, office-u,
#                                        office-u-qvn), found in $RETRACE_TEST_ROUTES/NAME.retrace
#                  [ARGS arg...]
#                  [CASES case qtest-args ...])
# Builds a Qt Test executable and registers it with CTest. With CASES, the executable is
# registered once per pair as NAME/case, run with that pair's Qt Test arguments (test functions,
# or function:row): a long test split so that CTest runs its parts side by side. Every test
# function of such an executable must be named in one of its cases. Each test runs headless
# (QT_QPA_PLATFORM=offscreen) with its own temporary directory as TMPDIR, which QTemporaryDir
# and QDir::tempPath() use.
set(RETRACE_TEST_LABELS unit integration gui slow)

function(retrace_add_test name)
  cmake_parse_arguments(T "NEEDS_APP;USES_ARENA_ROUTE" "TIMEOUT"
                        "SOURCES;LIBS;LABELS;ARGS;CASES;USES_ROUTES" ${ARGN})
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
  set(fixtures)
  if(T_USES_ARENA_ROUTE)
    retrace_add_arena_route_fixture()
    list(APPEND env RETRACE_ARENA_ROUTE=${RETRACE_ARENA_ROUTE})
    list(APPEND fixtures arena_route)
  endif()
  foreach(route IN LISTS T_USES_ROUTES)
    retrace_add_route_fixture(${route})
    list(APPEND fixtures route_${route})
  endforeach()
  if(T_USES_ROUTES)
    list(APPEND env RETRACE_TEST_ROUTES=${RETRACE_TEST_ROUTES})
  endif()
  set(tests)
  if(T_CASES)
    list(LENGTH T_CASES n)
    math(EXPR odd "${n} % 2")
    if(odd)
      message(FATAL_ERROR "retrace_add_test(${name}): CASES takes pairs: case qtest-args")
    endif()
    math(EXPR last "${n} - 1")
    set(case_lists)
    foreach(i RANGE 0 ${last} 2)
      math(EXPR j "${i} + 1")
      list(GET T_CASES ${i} case)
      list(GET T_CASES ${j} case_args)
      separate_arguments(case_argv UNIX_COMMAND "${case_args}")
      add_test(NAME ${name}/${case} COMMAND ${name} ${T_ARGS} ${case_argv})
      list(APPEND tests ${name}/${case})
      list(APPEND case_lists "${case_args}")
    endforeach()
    # Every function and row of the executable is in one of the cases.
    string(REPLACE ";" "\\;" escaped "${case_lists}")
    add_test(NAME ${name}/cases-cover
             COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${name}> "-DCASES=${escaped}"
                     -P ${PROJECT_SOURCE_DIR}/cmake/CheckTestCases.cmake)
    set_tests_properties(${name}/cases-cover PROPERTIES
      LABELS unit TIMEOUT 60 ENVIRONMENT "${env}")
  else()
    add_test(NAME ${name} COMMAND ${name} ${T_ARGS})
    set(tests ${name})
  endif()
  set_tests_properties(${tests} PROPERTIES
    LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT} ENVIRONMENT "${env}")
  if(fixtures)
    set_tests_properties(${tests} PROPERTIES FIXTURES_REQUIRED "${fixtures}")
  endif()
  set(RETRACE_LAST_TESTS ${tests} PARENT_SCOPE)
endfunction()

# The homing-arena route, taught once by `retrace teach` before the tests that replay it
# (USES_ARENA_ROUTE); they copy it, so none of them changes the shared folder.
set(RETRACE_ARENA_ROUTE ${CMAKE_BINARY_DIR}/test-fixtures/arena.retrace)
function(retrace_add_arena_route_fixture)
  # Once per build tree (if(TEST) sees only the current directory's tests): two setups would
  # teach into the same folder at once.
  get_property(added GLOBAL PROPERTY RETRACE_ARENA_ROUTE_FIXTURE)
  if(added)
    return()
  endif()
  set_property(GLOBAL PROPERTY RETRACE_ARENA_ROUTE_FIXTURE TRUE)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-fixtures)
  add_test(NAME fixture_arena_route
           COMMAND retrace teach --world builtin:homing-arena --out ${RETRACE_ARENA_ROUTE})
  set_tests_properties(fixture_arena_route PROPERTIES
    FIXTURES_SETUP arena_route LABELS integration TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8")
endfunction()

# The other routes taught once by `retrace teach` for the tests that replay them (USES_ROUTES):
# fixture route_NAME writes ${RETRACE_TEST_ROUTES}/NAME.retrace. The tests copy them
# (tests/support/ArenaRoute.h, copyTaughtRoute): a replay writes its feature cache into the route.
set(RETRACE_TEST_ROUTES ${CMAKE_BINARY_DIR}/test-fixtures/routes)
function(retrace_add_route_fixture name)
  if(name STREQUAL "arena-qvn")
    set(args --world builtin:homing-arena --method qvn)
  elseif(name STREQUAL "office-u")
    set(args --world builtin:office-u --method mvh)
  elseif(name STREQUAL "office-u-qvn")
    set(args --world builtin:office-u --method qvn)
  else()
    message(FATAL_ERROR "retrace_add_route_fixture: no route '${name}' "
                        "(arena-qvn, office-u, office-u-qvn; the MVH arena is USES_ARENA_ROUTE)")
  endif()
  get_property(added GLOBAL PROPERTY RETRACE_ROUTE_FIXTURE_${name})
  if(added)
    return()
  endif()
  set_property(GLOBAL PROPERTY RETRACE_ROUTE_FIXTURE_${name} TRUE)
  file(MAKE_DIRECTORY ${RETRACE_TEST_ROUTES})
  add_test(NAME fixture_route_${name}
           COMMAND retrace teach ${args} --out ${RETRACE_TEST_ROUTES}/${name}.retrace)
  set_tests_properties(fixture_route_${name} PROPERTIES
    FIXTURES_SETUP route_${name} LABELS integration TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8")
endfunction()
