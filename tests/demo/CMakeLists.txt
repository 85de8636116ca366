# gsbump demo (under xvfb-run) and gsbump study, end to end; the shader code quoted in
# docs/study/ against shaders/. Without GSBUMP_BUILD_DEMO only the window's tests go (and
# xvfb is not looked for); demo.not_built checks what `gsbump demo` says instead.
if(GSBUMP_BUILD_DEMO)
  find_program(XVFB_RUN xvfb-run REQUIRED)  # xvfb and xauth: scripts/bootstrap.sh installs them
  set(GSBUMP_DEMO_GROUPS no_display bad_arguments screenshot controls animation study)
else()
  set(XVFB_RUN none)  # the study group never starts an X server
  set(GSBUMP_DEMO_GROUPS study)
  add_test(NAME demo.not_built COMMAND bash -c [["$0" demo; echo "exit $?"]] $<TARGET_FILE:gsbump>)
  set_tests_properties(demo.not_built PROPERTIES PASS_REGULAR_EXPRESSION "this build has no demo.*exit 2")
endif()
find_program(GSBUMP_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_executable(demo_check demo_check.cpp)
target_link_libraries(demo_check PRIVATE gsbump_verify gsbump_warnings)  # reads PNGs by the io loader; no GL
foreach(group IN LISTS GSBUMP_DEMO_GROUPS)
  add_test(NAME demo.${group}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demo_test.sh $<TARGET_FILE:gsbump> $<TARGET_FILE:demo_check> ${XVFB_RUN} ${group}
                   $<TARGET_FILE:make_motion_fixtures>)
endforeach()
# xvfb-run -a picks a free display number, but two starting at once can pick the same one.
if(GSBUMP_BUILD_DEMO)
  set_tests_properties(demo.screenshot demo.controls demo.animation PROPERTIES RESOURCE_LOCK xvfb)
endif()
add_test(NAME demo.study_quotes_match_shaders
         COMMAND ${GSBUMP_PYTHON} ${PROJECT_SOURCE_DIR}/docs/study/quotes.py --check ${PROJECT_SOURCE_DIR})
add_executable(gsbump_demo_tests debug_views_test.cpp)
target_link_libraries(gsbump_demo_tests PRIVATE gsbump_app GTest::gtest_main gsbump_warnings)
gtest_discover_tests(gsbump_demo_tests TEST_PREFIX "demo." DISCOVERY_TIMEOUT 60)
