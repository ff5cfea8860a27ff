# World files: the loader, the writer, the built-in worlds and `retrace world`.
retrace_add_test(tst_world_loader
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_world_loader.cpp
  LIBS hardware opencv_imgcodecs LABELS unit)
retrace_add_test(tst_world_roundtrip
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_world_roundtrip.cpp
  LIBS hardware opencv_imgcodecs LABELS unit)
retrace_add_test(tst_world_builtins
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_world_builtins.cpp
  LIBS hardware LABELS unit)
retrace_add_test(tst_world_limits
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_world_limits.cpp
  LIBS hardware opencv_imgcodecs LABELS unit)
