# The installed package and the headless build, both through a fresh CMake run of their own
# (package_test.cmake):
#   package.install_consumer  `cmake --install` of this build tree into a temporary prefix,
#       then consumer/ configured with find_package(gsbump CONFIG) against it, built and
#       run (cornerTangents on a quad through <gsbump/gsbump.h>; gsbump::io linked too),
#       and consumer_c/, a C-only project, likewise (the C API, <gsbump/gsbump_c.h>)
#   package.integrate         examples/integrate built against the installed package; its picture of a
#       bumpy sphere against the installed `gsbump render --path gs` within 2/255 (integrate_check.py)
#   package.headless          gsbump configured with tests, benchmarks and the demo off in
#       a temporary build dir, proving GoogleTest, Google Benchmark, GLFW and xvfb are not
#       looked for, and gsbump_core built there
set(GSBUMP_PACKAGE_ARGS
  -DMODE_BUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR} -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer
  -DCONSUMER_C=${CMAKE_CURRENT_SOURCE_DIR}/consumer_c
  -DWORK=${CMAKE_CURRENT_BINARY_DIR} -DCXX=${CMAKE_CXX_COMPILER} -DC=${CMAKE_C_COMPILER}
  -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -DPYTHON=${Python3_EXECUTABLE} -DSANITIZE=$<IF:$<OR:$<BOOL:${GSBUMP_SANITIZE}>,$<BOOL:${GSBUMP_FUZZ}>>,ON,OFF>)
foreach(mode install_consumer integrate headless)
  add_test(NAME package.${mode}
           COMMAND ${CMAKE_COMMAND} -DMODE=${mode} ${GSBUMP_PACKAGE_ARGS} -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
  set_tests_properties(package.${mode} PROPERTIES TIMEOUT 600)
endforeach()
