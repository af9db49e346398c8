// Compiles the test executables' precompiled header once (tests/CMakeLists.txt); no code.
