# Agreement of core/mikktspace.h with the reference MikkTSpace (npm `mikktspace`, pinned in
# tests/package-lock.json, installed by `npm ci --prefix tests`): mikk_cases writes the
# cases, agree.mjs runs the reference on the same corners and compares. The fault tests
# inject a known bug and pass only when agree.mjs sees the disagreement.
add_executable(mikk_cases mikk_cases.cpp)
target_link_libraries(mikk_cases PRIVATE gsbump_scene gsbump_warnings)
find_program(GSBUMP_NODE node)  # the README test command installs it; absent, the tests fail naming node
if(NOT GSBUMP_NODE)
  set(GSBUMP_NODE node)
endif()
set(mikk_dir ${CMAKE_CURRENT_BINARY_DIR})
foreach(fault none no-handedness area-weights)
  set(expect "")
  if(NOT fault STREQUAL "none")
    set(expect "--expect-disagreement")
  endif()
  add_test(NAME mikktspace.agreement.${fault}
           COMMAND sh -c "rm -rf '${mikk_dir}/cases-${fault}' && mkdir -p '${mikk_dir}/cases-${fault}' && \"$0\" '${mikk_dir}/cases-${fault}' --fault ${fault} && '${GSBUMP_NODE}' '${CMAKE_CURRENT_SOURCE_DIR}/agree.mjs' '${mikk_dir}/cases-${fault}' ${expect}"
                   $<TARGET_FILE:mikk_cases>)
endforeach()
