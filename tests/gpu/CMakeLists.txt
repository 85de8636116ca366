add_executable(gsbump_gpu_tests
  gpu_fixture.cpp
  equivalence_test.cpp
  variant_test.cpp
  gl_errors_test.cpp
  fault_injection_test.cpp
  stability_test.cpp
  displacement_test.cpp
  texture_filter_test.cpp
  placement_test.cpp
  gltf_scene_test.cpp
)
target_link_libraries(gsbump_gpu_tests PRIVATE gsbump_app PkgConfig::STB GTest::gtest_main gsbump_warnings)
# Every GPU test runs once per backend; GSBUMP_TEST_BACKEND picks it.
foreach(backend egl osmesa)
  gtest_discover_tests(gsbump_gpu_tests TEST_PREFIX "gpu.${backend}." DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "GSBUMP_TEST_BACKEND=${backend}")
endforeach()
