# The strict JSON reader of every Retrace file, and the JSON reproducers of issue 14
# (tests/data/reproducers/*-json, also the fuzz corpus seeds) through `route check` and `world check`.
retrace_add_test(tst_strict_json SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_strict_json.cpp
                 LIBS core LABELS unit)
retrace_add_test(tst_json_reproducers SOURCES ${CMAKE_CURRENT_LIST_DIR}/tst_json_reproducers.cpp
                 LIBS opencv_core opencv_imgcodecs LABELS integration NEEDS_APP)
