# The simulated robot, its geometry, the simulation loop, camera failure injection, robot URIs.
retrace_add_test(tst_sim_robot SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_sim_robot.cpp
                 LIBS hardware LABELS unit)
retrace_add_test(tst_collision SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_collision.cpp
                 LIBS hardware LABELS unit)
retrace_add_test(tst_simulation SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_simulation.cpp
                 LIBS hardware LABELS unit)
retrace_add_test(tst_faulty_camera SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_faulty_camera.cpp
                 LIBS hardware LABELS unit)
retrace_add_test(tst_robot_factory SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_robot_factory.cpp
                 LIBS hardware LABELS unit)
