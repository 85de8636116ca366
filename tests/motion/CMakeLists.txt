# Motion fixtures gsbump makes itself (motion_fixtures.h): a skinned tube, a skinned tube
# with mirrored UV islands and a morphed plane with and without tangent deltas, each with
# a normal-map material. make_motion_fixtures writes them as glTF files with gsbump's
# writer; motion.fixtures_validate checks every file with the Khronos glTF-Validator
# (tests/export/validate.mjs; `bash scripts/bootstrap.sh test` installs it), and the
# gtests load them back (motion.*).
add_library(gsbump_motion_fixtures STATIC motion_fixtures.cpp)
target_include_directories(gsbump_motion_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gsbump_motion_fixtures PUBLIC gsbump_io PRIVATE PkgConfig::STB gsbump_warnings)

add_executable(make_motion_fixtures make_motion_fixtures.cpp)
target_link_libraries(make_motion_fixtures PRIVATE gsbump_motion_fixtures gsbump_warnings)

add_executable(gsbump_motion_tests motion_fixtures_test.cpp)
target_link_libraries(gsbump_motion_tests PRIVATE gsbump_motion_fixtures gsbump_scene GTest::gtest_main gsbump_warnings)
gtest_discover_tests(gsbump_motion_tests TEST_PREFIX "motion." DISCOVERY_TIMEOUT 60)

find_program(GSBUMP_NODE node)  # the README test command installs it
if(NOT GSBUMP_NODE)
  set(GSBUMP_NODE node)
endif()
add_test(NAME motion.fixtures_validate
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures_validate.py $<TARGET_FILE:make_motion_fixtures> ${GSBUMP_NODE})
# Pose by pose: compare at several times of every fixture on each backend, the faults of a
# skinning vertex stage caught, and `gsbump tangents --time` exports checked by the validator.
foreach(group egl osmesa export)
  add_test(NAME motion.posed_${group}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/posed_compare.py $<TARGET_FILE:gsbump> $<TARGET_FILE:make_motion_fixtures>
                   ${group} ${GSBUMP_NODE})
endforeach()
