retrace_add_test(tst_language SOURCES tst_language.cpp LIBS ui LABELS unit)
retrace_add_test(tst_calibration_wizard SOURCES tst_calibration_wizard.cpp LIBS ui LABELS gui)

# Each part of ui registers its tests in a *.cmake file of its own beside this one.
file(GLOB parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(part IN LISTS parts)
  include(${part})
endforeach()
