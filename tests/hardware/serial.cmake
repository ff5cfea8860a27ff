# Serial robot drivers: protocol codecs (unit) and drivers against firmware emulators on ptys.
retrace_add_test(tst_serial_codecs SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_serial_codecs.cpp
                 LIBS hardware LABELS unit)
foreach(protocol create2 kobuki arduino)
  retrace_add_test(tst_serial_${protocol}
                   SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_serial_${protocol}.cpp
                           ${CMAKE_CURRENT_LIST_DIR}/SerialLinkChecks.h
                   LIBS hardware LABELS integration TIMEOUT 120)
endforeach()
# End to end: MVH replay with the motion through the Create 2 driver and emulator, in simulated time.
retrace_add_test(tst_create2_replay SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_create2_replay.cpp
                 LIBS hardware LABELS integration TIMEOUT 240 USES_ARENA_ROUTE)
