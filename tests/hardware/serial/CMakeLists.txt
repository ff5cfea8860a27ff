# Serial robot drivers: protocol codecs (unit) and drivers against firmware emulators on ptys.
retrace_add_test(tst_serial_codecs SOURCES tst_serial_codecs.cpp LIBS hardware LABELS unit)
# Every driver check once per dialect (create2, kobuki, arduino: the test's global data rows).
retrace_add_test(tst_serial_link SOURCES tst_serial_link.cpp SerialLinkChecks.h
                 LIBS hardware LABELS integration TIMEOUT 240)
# End to end: MVH replay with the motion through the Create 2 driver and emulator, in simulated time.
retrace_add_test(tst_create2_replay SOURCES tst_create2_replay.cpp
                 LIBS hardware LABELS integration TIMEOUT 240 USES_ARENA_ROUTE)
