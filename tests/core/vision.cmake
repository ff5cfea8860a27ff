# Vision primitives: features, matching, epipolar geometry, camera files, match pictures.
set(_vision ${CMAKE_CURRENT_LIST_DIR})
retrace_add_test(tst_motion_geometry SOURCES ${_vision}/tst_motion_geometry.cpp ${_vision}/VisionScene.h
                 LIBS core LABELS unit)
retrace_add_test(tst_displacement_geometry
                 SOURCES ${_vision}/tst_displacement_geometry.cpp ${_vision}/VisionScene.h
                 LIBS core LABELS unit)
retrace_add_test(tst_feature_matching SOURCES ${_vision}/tst_feature_matching.cpp
                 LIBS core LABELS unit TIMEOUT 180)
retrace_add_test(tst_camera_file SOURCES ${_vision}/tst_camera_file.cpp LIBS core LABELS unit)
retrace_add_test(tst_match_drawing SOURCES ${_vision}/tst_match_drawing.cpp LIBS core LABELS unit)
retrace_add_test(tst_planar_motion SOURCES ${_vision}/tst_planar_motion.cpp ${_vision}/VisionScene.h
                 LIBS core LABELS unit)
retrace_add_test(tst_truncated_images SOURCES ${_vision}/tst_truncated_images.cpp
                 LIBS core LABELS integration NEEDS_APP)
retrace_add_test(tst_mat_buffer_pool SOURCES ${_vision}/tst_mat_buffer_pool.cpp LIBS core LABELS unit)
if("address" IN_LIST _retrace_sanitizers)
  # moc does not see the compiler's __SANITIZE_ADDRESS__: the poisoning test slot needs its own.
  target_compile_definitions(tst_mat_buffer_pool PRIVATE RETRACE_TEST_WITH_ASAN=1)
endif()
