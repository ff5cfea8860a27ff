# Tests of hardware/, one folder per folder of hardware/ (the files at hardware/'s top level: here).

# Robot URIs (hardware/RobotFactory).
retrace_add_test(tst_robot_factory SOURCES tst_robot_factory.cpp LIBS hardware LABELS unit)

add_subdirectory(camera)
add_subdirectory(serial)
add_subdirectory(sim)
