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

# The compiler enforces core <- hardware <- ui <- app (retrace_layer_include_root): a file compiled
# with a layer's include directories includes a header of its own layer or of one below it, and
# "No such file or directory" for one above. One test per pair, label unit, each a one-line probe
# (#include of the first header in the other layer's source list) run through the preprocessor,
# which resolves every include the header pulls in as a compile of the layer would.
set(layers core hardware ui app)
set(layer_targets core hardware ui retrace)
set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/include-probes)
foreach(i RANGE 3)
  list(GET layers ${i} layer)
  list(GET layer_targets ${i} target)
  # What a source of the layer is compiled with: its include directories, the ones of every
  # library it links included (Qt, OpenCV), and the language standard.
  file(GENERATE OUTPUT ${probe_dir}/${layer}.rsp
       CONTENT "-I$<JOIN:$<TARGET_PROPERTY:${target},INCLUDE_DIRECTORIES>,\n-I>\n")
  retrace_listed_sources(sources ${target})
  list(FILTER sources INCLUDE REGEX "\\.h$")
  list(GET sources 0 header)
  file(RELATIVE_PATH header_of_${layer} ${PROJECT_SOURCE_DIR} ${header})
endforeach()
foreach(i RANGE 3)
  list(GET layers ${i} from)
  foreach(j RANGE 3)
    list(GET layers ${j} to)
    set(header ${header_of_${to}})
    set(probe ${probe_dir}/${from}_includes_${to}.cpp)
    file(WRITE ${probe} "// A source of ${from}/ that includes a header of ${to}/.\n"
                        "#include \"${header}\"\n")
    if(j LESS_EQUAL i)
      set(name layering-include-${from}-sees-${to})
    else()
      set(name layering-include-${from}-refuses-${to})
    endif()
    add_test(NAME ${name}
             COMMAND ${CMAKE_CXX_COMPILER} @${probe_dir}/${from}.rsp -std=c++20 -fPIC -E
                     -o /dev/null ${probe})
    set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT 60)
    if(j GREATER i)
      string(REPLACE "." "\\." header_regex "${header}")
      set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION
        "${header_regex}: No such file or directory|'${header_regex}' file not found")
    endif()
  endforeach()
endforeach()
