# The simulated camera (hardware/sim/Renderer, SensorModel, SimCamera; retrace render/bench).
set(_render_dir ${CMAKE_CURRENT_LIST_DIR})
retrace_add_test(tst_render_geometry SOURCES ${_render_dir}/tst_render_geometry.cpp
                 LIBS hardware opencv_imgproc LABELS unit)
retrace_add_test(tst_render_determinism SOURCES ${_render_dir}/tst_render_determinism.cpp
                 LIBS hardware opencv_imgproc LABELS unit)
retrace_add_test(tst_render_occlusion SOURCES ${_render_dir}/tst_render_occlusion.cpp
                 LIBS hardware opencv_imgproc LABELS unit)
retrace_add_test(tst_render_realism SOURCES ${_render_dir}/tst_render_realism.cpp
                 LIBS hardware opencv_imgproc opencv_features2d opencv_calib3d LABELS integration)
