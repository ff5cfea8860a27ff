# The simulator (hardware/sim): the robot, its geometry, the simulation loop, camera failure
# injection, the renderer, world files, and homing on simulated routes.

# The simulated robot, its geometry, the simulation loop, camera failure injection.
retrace_add_test(tst_sim_robot SOURCES tst_sim_robot.cpp LIBS hardware LABELS unit)
retrace_add_test(tst_collision SOURCES tst_collision.cpp LIBS hardware LABELS unit)
retrace_add_test(tst_simulation SOURCES tst_simulation.cpp LIBS hardware LABELS unit)
retrace_add_test(tst_faulty_camera
                 SOURCES tst_faulty_camera.cpp ${PROJECT_SOURCE_DIR}/tests/support/FaultyCamera.cpp
                         ${PROJECT_SOURCE_DIR}/tests/support/FaultyCamera.h
                 LIBS hardware LABELS unit)

# The simulated camera (Renderer, SensorModel, SimCamera).
retrace_add_test(tst_render_geometry SOURCES tst_render_geometry.cpp
                 LIBS hardware opencv_imgproc LABELS unit)
retrace_add_test(tst_render_determinism SOURCES tst_render_determinism.cpp
                 LIBS hardware opencv_imgproc LABELS unit)
retrace_add_test(tst_render_occlusion SOURCES tst_render_occlusion.cpp
                 LIBS hardware opencv_imgproc LABELS unit)
retrace_add_test(tst_render_realism SOURCES tst_render_realism.cpp
                 LIBS hardware opencv_imgproc opencv_features2d opencv_calib3d LABELS integration)

# World files: the loader, the writer, the built-in worlds (tests/data/worlds: the fixtures).
retrace_add_test(tst_world_loader SOURCES tst_world_loader.cpp
                 LIBS hardware opencv_imgcodecs LABELS unit)
retrace_add_test(tst_world_roundtrip SOURCES tst_world_roundtrip.cpp
                 LIBS hardware opencv_imgcodecs LABELS unit)
retrace_add_test(tst_world_builtins SOURCES tst_world_builtins.cpp LIBS hardware LABELS unit)
retrace_add_test(tst_world_generator SOURCES tst_world_generator.cpp LIBS hardware LABELS unit)
retrace_add_test(tst_world_limits SOURCES tst_world_limits.cpp
                 LIBS hardware opencv_imgcodecs LABELS unit)

# A tilted camera: the teaching run estimates its mount (homing-arena, `retrace route info`).
retrace_add_test(tst_sim_teach_mount SOURCES tst_sim_teach_mount.cpp LIBS hardware core
                 LABELS integration NEEDS_APP)

# Local homing and whole routes replayed in the simulated worlds.
# One test: the tilted camera's figures are compared with the level camera's of the same run.
retrace_add_test(tst_sim_local_homing
                 SOURCES tst_sim_local_homing.cpp ${PROJECT_SOURCE_DIR}/app/experiments/StartOffset.cpp
                 LIBS hardware core LABELS integration slow TIMEOUT 900)
set_property(TEST tst_sim_local_homing APPEND PROPERTY ENVIRONMENT QTEST_FUNCTION_TIMEOUT=880000)
# Split into cases that CTest runs side by side (the suite's longest test).
retrace_add_test(tst_sim_route_replay SOURCES tst_sim_route_replay.cpp
                 LIBS hardware core LABELS integration slow TIMEOUT 900
                 CASES hall-rectangle replaysTheTaughtRoute:hall-rectangle
                       office-u-level replaysTheTaughtRoute:office-u-level-lens
                       office-u-pitch5 replaysTheTaughtRoute:office-u-pitch5-roll1.5-lens
                       office-u-pitch10 replaysTheTaughtRoute:office-u-pitch10-roll3-lens)
# One Qt Test function runs a whole route: beyond Qt Test's 300 s default under the sanitizers
# (RETRACE_ROUTE_REPLAY_WORLDS=all adds the hallways: run the executable by hand for them).
set_property(TEST ${RETRACE_LAST_TESTS} APPEND PROPERTY ENVIRONMENT QTEST_FUNCTION_TIMEOUT=890000)
