// A file of the source-list fixture (tests/cmake/sources/CMakeLists.txt); never compiled.
