# format-check: fails when a source file differs from .clang-format; format: rewrites them.
find_program(RETRACE_CLANG_FORMAT NAMES clang-format clang-format-14 REQUIRED)
if(TRUE)
  file(GLOB_RECURSE RETRACE_FORMAT_SOURCES CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/app/*.cpp ${PROJECT_SOURCE_DIR}/app/*.h
       ${PROJECT_SOURCE_DIR}/core/*.cpp ${PROJECT_SOURCE_DIR}/core/*.h
       ${PROJECT_SOURCE_DIR}/hardware/*.cpp ${PROJECT_SOURCE_DIR}/hardware/*.h
       ${PROJECT_SOURCE_DIR}/ui/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.h
       ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.h)
  add_custom_target(format-check
    COMMAND ${RETRACE_CLANG_FORMAT} --dry-run --Werror ${RETRACE_FORMAT_SOURCES}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Checking formatting against .clang-format" VERBATIM)
  add_custom_target(format
    COMMAND ${RETRACE_CLANG_FORMAT} -i ${RETRACE_FORMAT_SOURCES}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} VERBATIM)
  add_test(NAME format-check COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR}
                                     --target format-check)
  set_tests_properties(format-check PROPERTIES LABELS unit TIMEOUT 120)
endif()
