# Fuzz targets, one per input format (docs/fuzzing.md). Each retrace_fuzz_NAME executable
# defines LLVMFuzzerTestOneInput(); FuzzDriver.cpp gives it a main() that runs seed files and
# then deterministic mutations, or, with RETRACE_LIBFUZZER=ON under clang, libFuzzer does.
#
# Each target is registered twice with CTest, label `fuzz`:
#   retrace_fuzz_NAME_corpus    every file of corpus/NAME/, tests/data/reproducers/FORMAT/ and
#                               findings/NAME/ (what earlier mutation runs found)
#   retrace_fuzz_NAME_mutation  RUNS mutated inputs from a fixed seed (capped at 20 s), which
#                               writes a crashing input to BUILD/fuzz-artifacts/NAME/crash-HASH
set(RETRACE_FUZZ_CORPORA ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(RETRACE_FUZZ_REPRODUCERS ${PROJECT_SOURCE_DIR}/tests/data/reproducers)

add_library(retrace_fuzz_driver STATIC FuzzDriver.cpp FuzzMutator.cpp FuzzMutator.h)
target_include_directories(retrace_fuzz_driver PUBLIC ${PROJECT_SOURCE_DIR})

# retrace_add_fuzz_target(NAME FORMAT folder SOURCES file... LIBS target... RUNS n
#                         [MAX_LEN bytes] [DEFINITIONS def...])
function(retrace_add_fuzz_target name)
  cmake_parse_arguments(F "" "FORMAT;RUNS;MAX_LEN" "SOURCES;LIBS;DEFINITIONS" ${ARGN})
  if(NOT F_MAX_LEN)
    set(F_MAX_LEN 131072)  # deep enough nesting (50,000 levels) to find stack overflows
  endif()
  set(target retrace_fuzz_${name})
  add_executable(${target} ${F_SOURCES} FuzzScratch.h)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE ${F_DEFINITIONS})
  target_link_libraries(${target} PRIVATE ${F_LIBS})
  if(RETRACE_LIBFUZZER)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_link_libraries(${target} PRIVATE retrace_fuzz_driver)
  endif()

  set(seeds ${RETRACE_FUZZ_CORPORA}/${name})
  # The reproducers of fixed defects, when this branch has any (the folder may not exist yet;
  # the in-tree driver skips a missing folder, libFuzzer would not).
  set(reproducers ${RETRACE_FUZZ_REPRODUCERS}/${F_FORMAT})
  file(GLOB _known CONFIGURE_DEPENDS ${reproducers}/*)
  if(EXISTS ${reproducers} OR NOT RETRACE_LIBFUZZER)
    list(APPEND seeds ${reproducers})
  endif()
  # The inputs the mutation runs found (findings/NAME/), kept as regression cases.
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/findings/${name})
    list(APPEND seeds ${CMAKE_CURRENT_SOURCE_DIR}/findings/${name})
  endif()
  set(tmp ${CMAKE_BINARY_DIR}/test-tmp/${target})
  set(artifacts ${CMAKE_BINARY_DIR}/fuzz-artifacts/${name})
  file(MAKE_DIRECTORY ${tmp} ${artifacts})
  set(env QT_QPA_PLATFORM=offscreen TMPDIR=${tmp})

  add_test(NAME ${target}_corpus COMMAND ${target} ${seeds} -runs=0 -timeout=30)
  add_test(NAME ${target}_mutation
           COMMAND ${target} ${seeds} -runs=${F_RUNS} -seed=1 -max_len=${F_MAX_LEN} -max_total_time=20 -timeout=10
                   -artifact_prefix=${artifacts}/)
  set_tests_properties(${target}_corpus ${target}_mutation PROPERTIES
    LABELS fuzz TIMEOUT 90 ENVIRONMENT "${env}")
endfunction()

retrace_add_fuzz_target(route_json FORMAT route-json SOURCES fuzz_route_json.cpp LIBS core
                        RUNS 3000)
retrace_add_fuzz_target(world_json FORMAT world-json SOURCES fuzz_world_json.cpp LIBS hardware
                        RUNS 3000)
retrace_add_fuzz_target(camera_yaml FORMAT camera-yaml SOURCES fuzz_camera_yaml.cpp LIBS core
                        RUNS 3000)
retrace_add_fuzz_target(feature_cache FORMAT feature-cache SOURCES fuzz_feature_cache.cpp
                        LIBS core RUNS 3000)
foreach(dialect create2 kobuki arduino)
  retrace_add_fuzz_target(serial_${dialect} FORMAT serial-${dialect} SOURCES fuzz_serial.cpp
                          LIBS hardware DEFINITIONS RETRACE_FUZZ_DIALECT=${dialect} RUNS 600
                          MAX_LEN 4096)
endforeach()
