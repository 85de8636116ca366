# cmake -DMODE=install_consumer|headless -DMODE_BUILD=<this build> -DSOURCE=<gsbump source>
#       -DCONSUMER=<consumer dir> -DCONSUMER_C=<C consumer dir> -DWORK=<scratch dir> -DCXX=.. -DC=.. -DBUILD_TYPE=..
#       -DSANITIZE=ON|OFF -DPYTHON=..
#       -P package_test.cmake
# Every step runs a fresh cmake in its own directory under WORK; any failure is fatal.
cmake_minimum_required(VERSION 3.25)

function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}")
  endif()
  message(STATUS "ok: ${what}")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

set(compilers -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_C_COMPILER=${C} -DCMAKE_BUILD_TYPE=${BUILD_TYPE})

if(MODE STREQUAL "install_consumer")
  set(prefix ${WORK}/install)
  set(cbuild ${WORK}/consumer-build)
  set(ccbuild ${WORK}/consumer-c-build)
  file(REMOVE_RECURSE ${prefix} ${cbuild} ${ccbuild})
  step("cmake --install ${MODE_BUILD}" ${CMAKE_COMMAND} --install ${MODE_BUILD} --prefix ${prefix})
  foreach(f include/gsbump/gsbump.h include/gsbump/gsbump_c.h include/gsbump/core/mesh.h include/gsbump/io/asset.h bin/gsbump)
    if(NOT EXISTS ${prefix}/${f})
      message(FATAL_ERROR "not installed: ${prefix}/${f}")
    endif()
  endforeach()
  # Only the library's headers: everything under include/ is include/gsbump/..., and no
  # oracle (src/verify), scene (src/scene) or GL-side header is among them.
  file(GLOB_RECURSE installed RELATIVE ${prefix}/include ${prefix}/include/*)
  foreach(h IN LISTS installed)
    get_filename_component(name ${h} NAME_WE)
    if(NOT h MATCHES "^gsbump/" OR name MATCHES "^(error_budget|frame_check|reference_shading|stability_battery|analytic_reference|image_compare|median_interval|svg_plot|shading|texture_sampling|scene|displacement|mesh_scene|renderer|context)$")
      message(FATAL_ERROR "installed a header that is not the library's: include/${h}")
    endif()
  endforeach()
  list(LENGTH installed count)
  message(STATUS "${count} headers installed, all under include/gsbump, none an oracle's")
  set(extra)
  if(SANITIZE)  # the installed static libraries carry ASan/UBSan: the consumer links the runtimes
    list(APPEND extra -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
  endif()
  step("configure the consumer" ${CMAKE_COMMAND} -S ${CONSUMER} -B ${cbuild} ${compilers} -DCMAKE_PREFIX_PATH=${prefix} ${extra})
  step("build the consumer" ${CMAKE_COMMAND} --build ${cbuild})
  step("run the consumer" ${cbuild}/gsbump_consumer)
  message(STATUS "${step_output}")
  if(NOT step_output MATCHES "tangent 1 0 0 1")
    message(FATAL_ERROR "the consumer printed no tangent (1, 0, 0, +1):\n${step_output}")
  endif()
  # The C API from a project that enables C only: gsbump's config adds the C++ runtime that
  # the C driver leaves out.
  step("configure the C consumer" ${CMAKE_COMMAND} -S ${CONSUMER_C} -B ${ccbuild} ${compilers} -DCMAKE_PREFIX_PATH=${prefix} ${extra})
  step("build the C consumer" ${CMAKE_COMMAND} --build ${ccbuild})
  step("run the C consumer" ${ccbuild}/gsbump_consumer_c)
  message(STATUS "${step_output}")
  if(NOT step_output MATCHES "c tangent 1 0 0 1" OR NOT step_output MATCHES "refused: invalid-input: gsb_corner_tangents: tangent_count is 5")
    message(FATAL_ERROR "the C consumer printed no tangent (1, 0, 0, +1) or no refusal:\n${step_output}")
  endif()
elseif(MODE STREQUAL "integrate")
  # The integrator's example (examples/integrate) built against the installed package, drawing a mesh
  # with the installed kit's geometry-stage setup in its own pipeline; its picture against the installed
  # `gsbump render --mesh MESH --path gs --size 256x256`, within 2/255 per channel. And the check itself
  # checked: `--path up` (a different frame by design) must exceed that.
  set(prefix ${WORK}/integrate-install)
  set(ebuild ${WORK}/integrate-build)
  set(mesh ${WORK}/integrate-mesh)
  file(REMOVE_RECURSE ${prefix} ${ebuild} ${mesh})
  file(MAKE_DIRECTORY ${mesh})
  step("cmake --install ${MODE_BUILD}" ${CMAKE_COMMAND} --install ${MODE_BUILD} --prefix ${prefix})
  foreach(f tangent_setup.geom passthrough.vert shade.frag lib/frame_kernel.glsl kernels/lengyel.glsl kernels/kilgard.glsl kernels/up.glsl
          lib/shared_defs.glsl lib/capture_record.glsl shared.defs)
    if(NOT EXISTS ${prefix}/share/gsbump/shaders/${f})
      message(FATAL_ERROR "the shader kit is not installed: share/gsbump/shaders/${f}")
    endif()
  endforeach()
  set(extra)
  if(SANITIZE)
    list(APPEND extra -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
  endif()
  step("write the mesh" ${PYTHON} ${CMAKE_CURRENT_LIST_DIR}/integrate_check.py fixture ${mesh})
  step("configure examples/integrate" ${CMAKE_COMMAND} -S ${SOURCE}/examples/integrate -B ${ebuild} ${compilers} -DCMAKE_PREFIX_PATH=${prefix} ${extra})
  step("build examples/integrate" ${CMAKE_COMMAND} --build ${ebuild})
  step("run the example" ${ebuild}/gsbump_integrate ${mesh}/bumpy-sphere.obj ${WORK}/integrate-example.png)
  message(STATUS "${step_output}")
  step("gsbump render --path gs" ${prefix}/bin/gsbump render --mesh ${mesh}/bumpy-sphere.obj --path gs --size 256x256 --out ${WORK}/integrate-gs.png)
  step("the example against gsbump render" ${PYTHON} ${CMAKE_CURRENT_LIST_DIR}/integrate_check.py diff ${WORK}/integrate-example.png ${WORK}/integrate-gs.png 2)
  message(STATUS "${step_output}")
  step("gsbump render --path up" ${prefix}/bin/gsbump render --mesh ${mesh}/bumpy-sphere.obj --path up --size 256x256 --out ${WORK}/integrate-up.png)
  execute_process(COMMAND ${PYTHON} ${CMAKE_CURRENT_LIST_DIR}/integrate_check.py diff ${WORK}/integrate-example.png ${WORK}/integrate-up.png 2
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  if(rc EQUAL 0)
    message(FATAL_ERROR "the comparison did not tell the example's gs picture from up's:\n${out}")
  endif()
  message(STATUS "ok: up's picture is told apart: ${out}")
elseif(MODE STREQUAL "headless")
  set(hbuild ${WORK}/headless-build)
  file(REMOVE_RECURSE ${hbuild})
  # Disabling the packages makes a REQUIRED find_package of any of them a configure error.
  step("configure with tests, benchmarks and demo off" ${CMAKE_COMMAND} -S ${SOURCE} -B ${hbuild} ${compilers}
       -DGSBUMP_BUILD_TESTS=OFF -DGSBUMP_BUILD_BENCHMARKS=OFF -DGSBUMP_BUILD_DEMO=OFF
       -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON)
  file(READ ${hbuild}/CMakeCache.txt cache)
  foreach(looked GTest_DIR benchmark_DIR GLFW_ XVFB_RUN)
    string(FIND "${cache}" "${looked}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "the headless configure looked for ${looked} (${hbuild}/CMakeCache.txt)")
    endif()
  endforeach()
  step("build gsbump_core headless" ${CMAKE_COMMAND} --build ${hbuild} --target gsbump_core)
else()
  message(FATAL_ERROR "MODE must be install_consumer, integrate or headless, not '${MODE}'")
endif()
