# app: the retrace executable, a thin main() plus the command line.
file(GLOB_RECURSE RETRACE_APP_SOURCES CONFIGURE_DEPENDS *.cpp *.h)
qt_add_executable(retrace ${RETRACE_APP_SOURCES})
target_link_libraries(retrace PRIVATE ui hardware core Qt6::Core Qt6::Gui Qt6::Widgets)
target_compile_definitions(retrace PRIVATE RETRACE_VERSION="${PROJECT_VERSION}")
set_target_properties(retrace PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
