add_executable(gsbump_unit_tests
  lengyel_test.cpp
  kilgard_test.cpp
  torus_test.cpp
  texture_test.cpp
  mesh_test.cpp
  scene_test.cpp
  budget_test.cpp
  image_compare_test.cpp
  stability_test.cpp
  displacement_test.cpp
  fast_tangents_test.cpp
  mesh_view_test.cpp
  placement_test.cpp
  animation_test.cpp
  deformation_test.cpp
  up_frame_test.cpp
  mikktspace_test.cpp
  median_interval_test.cpp
  method_tangents_test.cpp
  pair_verdict_test.cpp
  # The verdict's rules are GL-free: its one file is compiled in (src/check links GL).
  ${PROJECT_SOURCE_DIR}/src/check/pair_verdict.cpp
)
target_link_libraries(gsbump_unit_tests PRIVATE gsbump_verify GTest::gtest_main gsbump_warnings)
gtest_discover_tests(gsbump_unit_tests TEST_PREFIX "unit." DISCOVERY_TIMEOUT 60)

# The library (include/gsbump, src/core), the scenes, the oracles and the baker must build without
# any GL, EGL, OSMesa, GLFW or loader header.
foreach(room src/core src/scene src/verify src/bake include/gsbump)
  string(REPLACE "/" "_" name ${room})
  add_test(NAME unit.${name}_is_gl_free
           COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/${room} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_gl_free.cmake)
endforeach()
# The library includes nothing of the other rooms: no "scene/..." or "verify/..." include
# under include/gsbump or src/core (what is installed must compile on its own).
add_test(NAME unit.library_includes_only_the_library
         COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_library_room.cmake)

# shaders/shared.defs is the one source of what the C++ and the GLSL share: no file
# defines its names or writes its units, locations or feedback layout by hand; the
# generated files are current; the generator refuses a malformed table.
add_test(NAME unit.shared_defs_single_source
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_shared_defs.py single-source ${PROJECT_SOURCE_DIR})
add_test(NAME unit.shared_defs_up_to_date
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_shared_defs.py up-to-date ${PROJECT_SOURCE_DIR}
                 ${GSBUMP_GENERATED_DIR})
add_test(NAME unit.shared_defs_refuses_malformed_tables
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_shared_defs.py refuses ${PROJECT_SOURCE_DIR})

# The C API (include/gsbump/gsbump_c.h) from a C11 program. gsbump_core is a static C++
# library, so the program links with the C++ compiler driver (libstdc++, libm): CMake
# would pick it from gsbump_core's CXX link language anyway; LINKER_LANGUAGE says so.
add_executable(gsbump_c_api_test c_api_test.c)
set_target_properties(gsbump_c_api_test PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF LINKER_LANGUAGE CXX)
target_compile_options(gsbump_c_api_test PRIVATE -Wpedantic)
target_link_libraries(gsbump_c_api_test PRIVATE gsbump_core gsbump_warnings)
add_test(NAME unit.c_api COMMAND gsbump_c_api_test)
