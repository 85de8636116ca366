add_executable(gsbump_io_tests io_test.cpp bad_input_test.cpp)
target_link_libraries(gsbump_io_tests PRIVATE gsbump_io PkgConfig::STB GTest::gtest_main gsbump_warnings)
gtest_discover_tests(gsbump_io_tests TEST_PREFIX "io." DISCOVERY_TIMEOUT 60)
