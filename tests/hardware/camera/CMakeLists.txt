# The cameras (hardware/camera): image folders and video files, the frame grabber and watchdog.
retrace_add_test(tst_camera_streams SOURCES tst_camera_streams.cpp LIBS hardware LABELS unit)
retrace_add_test(tst_camera_watchdog SOURCES tst_camera_watchdog.cpp LIBS hardware LABELS unit)
