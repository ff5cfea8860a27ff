# retrace_listed_sources(OUT_VAR TARGET...)
# The files listed in the SOURCES of the TARGETs, as absolute paths; generated files (moc, rcc)
# and generator expressions left out.
function(retrace_listed_sources out_var)
  set(result "")
  foreach(target IN LISTS ARGN)
    get_target_property(sources ${target} SOURCES)
    get_target_property(dir ${target} SOURCE_DIR)
    foreach(source IN LISTS sources)
      if(source MATCHES "^\\$<")
        continue()
      endif()
      cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY ${dir} NORMALIZE)
      get_source_file_property(generated ${source} TARGET_DIRECTORY ${target} GENERATED)
      if(NOT generated)
        list(APPEND result ${source})
      endif()
    endforeach()
  endforeach()
  set(${out_var} ${result} PARENT_SCOPE)
endfunction()

# retrace_check_source_lists(FOLDER TARGET [FOLDER TARGET]...)
# Each FOLDER (relative to the current source folder) has its sources listed explicitly in the
# CMakeLists.txt that creates TARGET. Fails at configure time, naming every file, when
#   - a .cpp or .h under a FOLDER is in the SOURCES of none of the TARGETs (a forgotten file), or
#   - a listed file of a TARGET does not exist (a renamed or deleted file still listed).
# The folders are globbed with CONFIGURE_DEPENDS only for this check, never to build: adding a
# file makes the next build configure again, and the check tells where to list it.
function(retrace_check_source_lists)
  list(LENGTH ARGN n)
  math(EXPR odd "${n} % 2")
  if(n EQUAL 0 OR odd)
    message(FATAL_ERROR "retrace_check_source_lists: give FOLDER TARGET pairs")
  endif()

  set(listed "")
  set(problems "")
  set(pairs ${ARGN})
  while(pairs)
    list(POP_FRONT pairs folder target)
    get_target_property(dir ${target} SOURCE_DIR)
    file(RELATIVE_PATH lists_file ${CMAKE_SOURCE_DIR} ${dir}/CMakeLists.txt)
    retrace_listed_sources(sources ${target})
    list(APPEND listed ${sources})
    foreach(source IN LISTS sources)
      if(NOT EXISTS ${source})
        file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR} ${source})
        string(APPEND problems "\n  ${rel}: listed in ${lists_file} (target ${target}), "
                               "but there is no such file: correct or remove the line")
      endif()
    endforeach()
  endwhile()

  set(pairs ${ARGN})
  while(pairs)
    list(POP_FRONT pairs folder target)
    get_target_property(dir ${target} SOURCE_DIR)
    file(RELATIVE_PATH lists_file ${CMAKE_SOURCE_DIR} ${dir}/CMakeLists.txt)
    file(GLOB_RECURSE found CONFIGURE_DEPENDS
         ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.h)
    list(SORT found)
    foreach(file IN LISTS found)
      cmake_path(NORMAL_PATH file)
      if(NOT file IN_LIST listed)
        file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR} ${file})
        string(APPEND problems "\n  ${rel}: in no source list: add it to ${lists_file} "
                               "(target ${target}), or delete it")
      endif()
    endforeach()
  endwhile()

  if(problems)
    message(FATAL_ERROR "Source lists out of date:${problems}\n"
                        "Each folder's CMakeLists.txt lists its files one per line, sorted, "
                        "grouped by subfolder.")
  endif()
endfunction()
