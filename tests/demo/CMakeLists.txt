# gsbump demo (under xvfb-run) and gsbump study, end to end; the shader code quoted in
# docs/study/ against shaders/.
find_program(XVFB_RUN xvfb-run REQUIRED)  # xvfb and xauth: scripts/bootstrap.sh installs them
find_program(GSBUMP_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_executable(demo_check demo_check.cpp)
target_link_libraries(demo_check PRIVATE gsbump_app gsbump_warnings)
foreach(group no_display bad_arguments screenshot controls study)
  add_test(NAME demo.${group}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demo_test.sh $<TARGET_FILE:gsbump> $<TARGET_FILE:demo_check> ${XVFB_RUN} ${group})
endforeach()
# xvfb-run -a picks a free display number, but two starting at once can pick the same one.
set_tests_properties(demo.screenshot demo.controls PROPERTIES RESOURCE_LOCK xvfb)
add_test(NAME demo.study_quotes_match_shaders
         COMMAND ${GSBUMP_PYTHON} ${CMAKE_SOURCE_DIR}/docs/study/quotes.py --check ${CMAKE_SOURCE_DIR})
add_executable(gsbump_demo_tests debug_views_test.cpp)
target_link_libraries(gsbump_demo_tests PRIVATE gsbump_app GTest::gtest_main gsbump_warnings)
gtest_discover_tests(gsbump_demo_tests TEST_PREFIX "demo." DISCOVERY_TIMEOUT 60)
