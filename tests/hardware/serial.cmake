# Serial robot drivers: protocol codecs (unit) and drivers against firmware emulators on ptys.
retrace_add_test(tst_serial_codecs SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_serial_codecs.cpp
                 LIBS hardware LABELS unit)
foreach(protocol create2 kobuki arduino)
  retrace_add_test(tst_serial_${protocol}
                   SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_serial_${protocol}.cpp
                           ${CMAKE_CURRENT_LIST_DIR}/SerialLinkChecks.h
                   LIBS hardware LABELS integration TIMEOUT 120)
endforeach()
