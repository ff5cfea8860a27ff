retrace_add_test(tst_reference_selector SOURCES tst_reference_selector.cpp LIBS core LABELS unit)
retrace_add_test(tst_view_warnings SOURCES tst_view_warnings.cpp LIBS core opencv_imgcodecs opencv_imgproc
                 LABELS unit)
