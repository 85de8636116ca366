add_executable(gsbump_io_tests io_test.cpp bad_input_test.cpp gltf_scene_test.cpp pose_test.cpp obj_wild_test.cpp encoding_test.cpp
                               motion_writer_test.cpp)
target_link_libraries(gsbump_io_tests PRIVATE gsbump_scene PkgConfig::STB GTest::gtest_main gsbump_warnings)
gtest_discover_tests(gsbump_io_tests TEST_PREFIX "io." DISCOVERY_TIMEOUT 60)
# src/io is GL-free like src/core: the loaders run without a context (and in the fuzzers).
add_test(NAME io.io_is_gl_free
         COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/src/io -P ${PROJECT_SOURCE_DIR}/tests/unit/check_gl_free.cmake)
