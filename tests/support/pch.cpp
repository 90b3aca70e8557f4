// The unit that builds the tests' shared precompiled header (tests/CMakeLists.txt, HTAMP_TEST_PCH).
