# Vision primitives: features, matching, epipolar geometry, camera files, match pictures.
retrace_add_test(tst_motion_geometry SOURCES tst_motion_geometry.cpp VisionScene.h
                 LIBS core LABELS unit)
retrace_add_test(tst_displacement_geometry SOURCES tst_displacement_geometry.cpp VisionScene.h
                 LIBS core LABELS unit)
retrace_add_test(tst_feature_matching SOURCES tst_feature_matching.cpp
                 LIBS core LABELS unit TIMEOUT 180)
retrace_add_test(tst_camera_file SOURCES tst_camera_file.cpp LIBS core LABELS unit)
retrace_add_test(tst_camera_mount_geometry SOURCES tst_camera_mount_geometry.cpp VisionScene.h
                 LIBS core LABELS unit)
retrace_add_test(tst_match_drawing SOURCES tst_match_drawing.cpp LIBS core LABELS unit)
retrace_add_test(tst_planar_motion SOURCES tst_planar_motion.cpp VisionScene.h
                 LIBS core LABELS unit)
retrace_add_test(tst_truncated_images SOURCES tst_truncated_images.cpp
                 LIBS core LABELS integration NEEDS_APP)
retrace_add_test(tst_mount_estimation SOURCES tst_mount_estimation.cpp VisionScene.h
                 LIBS core LABELS unit)
retrace_add_test(tst_mat_buffer_pool SOURCES tst_mat_buffer_pool.cpp LIBS core LABELS unit)
if("address" IN_LIST _retrace_sanitizers)
  # moc does not see the compiler's __SANITIZE_ADDRESS__: the poisoning test slot needs its own.
  target_compile_definitions(tst_mat_buffer_pool PRIVATE RETRACE_TEST_WITH_ASAN=1)
endif()
retrace_add_test(tst_guided_matching SOURCES tst_guided_matching.cpp VisionScene.h
                 LIBS core LABELS unit)
