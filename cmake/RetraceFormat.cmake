# format-check: fails when a source file differs from .clang-format; format: rewrites them.
# clang-format is optional: without it the configure succeeds and says that the format-check
# test is not registered (scripts/install-deps.sh installs it, so the CI runs the check).
find_program(RETRACE_CLANG_FORMAT NAMES clang-format clang-format-14)
if(RETRACE_CLANG_FORMAT)
  # A glob, unlike the build's source lists: the check covers every C++ file there is, the tests'
  # and any file that no target lists yet, and CONFIGURE_DEPENDS picks up a new one.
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
else()
  message(STATUS "Retrace: clang-format not found: the format-check test is not registered and "
                 "there are no format/format-check targets (install clang-format, e.g. with "
                 "scripts/install-deps.sh, and configure again)")
endif()
