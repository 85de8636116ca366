# Google Benchmark for the CPU tangent generators (timing goals live here, never in tests).
find_package(benchmark REQUIRED)
add_executable(gsbump_benchmarks tangent_benchmark.cpp)
target_link_libraries(gsbump_benchmarks PRIVATE gsbump_verify benchmark::benchmark gsbump_warnings)
# A smoke run so CI proves the benchmarks build and run; it asserts no time. The threaded
# rows run at 16,384 triangles, the smallest size that uses two threads.
add_test(NAME benchmark.smoke COMMAND gsbump_benchmarks "--benchmark_filter=/1024$|Threads/16384/" --benchmark_min_time=0.01)
# The compute method against cpu on llvmpipe or a GPU (docs/results.md, "compute"); the
# smoke run proves it runs and asserts no time.
add_executable(gsbump_compute_bench compute_setup_bench.cpp)
target_link_libraries(gsbump_compute_bench PRIVATE gsbump_gl gsbump_warnings)
add_test(NAME benchmark.compute_smoke COMMAND gsbump_compute_bench --tess 16,8 --size 32 --rounds 1 --frames 1)
# The geometry stage's interface variants and vertex order against gs, cpu and cpu-smooth
# (docs/results.md, "The geometry stage's variants"); the smoke run proves it runs, that
# every variant's pixels are gs's bit for bit (it exits 1 otherwise), and asserts no time.
add_executable(gsbump_gs_stage_bench gs_stage_bench.cpp)
target_link_libraries(gsbump_gs_stage_bench PRIVATE gsbump_gl gsbump_warnings)
add_test(NAME benchmark.gs_stage_smoke COMMAND gsbump_gs_stage_bench --tess 16,8 --size 32 --rounds 1 --frames 1)
# Where a pass's setup goes (docs/results.md, "Setup at 1M triangles, where the time goes");
# the smoke run proves it runs and asserts no time.
add_executable(gsbump_setup_bench setup_cost_bench.cpp)
target_link_libraries(gsbump_setup_bench PRIVATE gsbump_gl gsbump_warnings)
add_test(NAME benchmark.setup_smoke COMMAND gsbump_setup_bench --tess 16,8 --size 32 --rounds 1)
