# Tests of core/, one folder per folder of core/ (the files at core/'s top level: here).

# Crafted input files (issue 14): the one reader of user files, image headers and nesting bounds.
retrace_add_test(tst_input_files
                 SOURCES tst_input_files.cpp ${PROJECT_SOURCE_DIR}/tests/support/InputReproducers.h
                 LIBS core opencv_core opencv_imgcodecs ZLIB::ZLIB LABELS unit)
# The strict JSON reader of every Retrace file.
retrace_add_test(tst_strict_json SOURCES tst_strict_json.cpp LIBS core LABELS unit)

add_subdirectory(baselines)
add_subdirectory(calibration)
add_subdirectory(dataset)
add_subdirectory(homing)
add_subdirectory(route)
add_subdirectory(teach)
add_subdirectory(vision)
