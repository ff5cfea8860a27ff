include(RetraceTesting)

add_library(retrace_test_support STATIC support/RetraceProcess.cpp support/RetraceProcess.h)
target_include_directories(retrace_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(retrace_test_support PUBLIC Qt6::Core Qt6::Test)

add_subdirectory(cmake)
add_subdirectory(app)
add_subdirectory(core)
add_subdirectory(hardware)
add_subdirectory(ui)
add_subdirectory(fuzz)
