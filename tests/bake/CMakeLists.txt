# `gsbump bake` on low/high pairs gsbump makes itself (bake_pairs.h: a displaced torus and
# sphere over coarse ones, a strip with mirrored UV islands, a cube-sphere with seams across
# curvature). gsbump_bake_tests checks the bake's arithmetic (core/normal_bake.h) and the
# baker on meshes with known answers, without GL; bake.roundtrip_* runs `gsbump bake
# --check` for gs, cpu-smooth and mikktspace on every pair, and the faults.
add_library(gsbump_bake_pairs STATIC bake_pairs.cpp)
target_include_directories(gsbump_bake_pairs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gsbump_bake_pairs PUBLIC gsbump_core PRIVATE gsbump_warnings)

add_executable(make_bake_pairs make_bake_pairs.cpp)
target_link_libraries(make_bake_pairs PRIVATE gsbump_bake_pairs gsbump_warnings)

add_executable(gsbump_bake_tests bake_math_test.cpp baker_test.cpp)
target_link_libraries(gsbump_bake_tests PRIVATE gsbump_bake gsbump_bake_pairs GTest::gtest_main gsbump_warnings)
gtest_discover_tests(gsbump_bake_tests TEST_PREFIX "bake." DISCOVERY_TIMEOUT 60)

foreach(group matched faults)
  add_test(NAME bake.roundtrip_${group}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bake_roundtrip.py $<TARGET_FILE:gsbump> $<TARGET_FILE:make_bake_pairs> ${group})
endforeach()
add_test(NAME bake.cli COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bake_cli_test.py $<TARGET_FILE:gsbump> $<TARGET_FILE:make_bake_pairs>)
