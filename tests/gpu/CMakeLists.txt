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
  deformation_test.cpp
  gltf_scene_test.cpp
  up_method_test.cpp
  twin_test.cpp
  compute_method_test.cpp
  gs_stage_variant_test.cpp
  shared_defs_test.cpp
  export_capture_test.cpp
  filled_buffer_test.cpp
  verdict_test.cpp
)
target_link_libraries(gsbump_gpu_tests PRIVATE gsbump_check PkgConfig::STB GTest::gtest_main gsbump_warnings)
# Every GPU test runs once per backend; GSBUMP_TEST_BACKEND picks it.
foreach(backend egl osmesa)
  gtest_discover_tests(gsbump_gpu_tests TEST_PREFIX "gpu.${backend}." DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "GSBUMP_TEST_BACKEND=${backend}")
endforeach()
# The GPU tests link the check engines, not the app, so no GLFW (check_no_glfw.cmake).
# The same script on `gsbump` itself, which links the demo's window, must fail: the check
# can see GLFW when it is there.
find_program(GSBUMP_READELF readelf REQUIRED)
find_program(GSBUMP_NM nm REQUIRED)
add_test(NAME gpu.tests_link_no_glfw
         COMMAND ${CMAKE_COMMAND} -DREADELF=${GSBUMP_READELF} -DNM=${GSBUMP_NM} -DFILE=$<TARGET_FILE:gsbump_gpu_tests>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_glfw.cmake)
if(GSBUMP_BUILD_DEMO)
  add_test(NAME gpu.glfw_check_sees_the_demo
           COMMAND ${CMAKE_COMMAND} -DREADELF=${GSBUMP_READELF} -DNM=${GSBUMP_NM} -DFILE=$<TARGET_FILE:gsbump>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_glfw.cmake)
  set_tests_properties(gpu.glfw_check_sees_the_demo PROPERTIES PASS_REGULAR_EXPRESSION "links GLFW")
endif()
