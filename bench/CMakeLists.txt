# Benchmarks beyond `dermis bench` (bench/README.md). Google Benchmark and Python 3 are
# optional: without them the microbenchmark, or the suite's smoke test, is left out.

# bench/run --quick (label "bench"): the whole benchmark suite at small sizes and 2 frames,
# about 3 min on llvmpipe (173 s on 2 cores under ctest -j2); skipped (77) without the head's assets. Python 3 (standard library) runs
# the script; a machine without it (a bare Debian) just does not get the test.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(DERMIS_BUILD_TESTS AND Python3_Interpreter_FOUND)
    set(results "${PROJECT_BINARY_DIR}/bench-results")
    file(MAKE_DIRECTORY "${results}")
    add_test(NAME BenchRunQuick
             COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/run" --quick
                     --skip-without-assets --out "${results}"
                     --dermis "$<TARGET_FILE:dermis>")
    set_tests_properties(BenchRunQuick PROPERTIES LABELS bench TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()

find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
    message(STATUS "Google Benchmark not found: dermis_bench_blur is not built")
    return()
endif()

# The blur chain's kernel against a bare separable Gaussian and a compute-shader version
# (BlurKernelBench.cpp); its shaders are bench/shaders, embedded as benchShaders().
add_executable(dermis_bench_blur BlurKernelBench.cpp)
dermis_embed_shaders(dermis_bench_blur "${CMAKE_CURRENT_SOURCE_DIR}/shaders" FUNCTION benchShaders)
target_link_libraries(dermis_bench_blur PRIVATE dermis_core dermis_platform benchmark::benchmark
                      dermis_warnings)
set_target_properties(dermis_bench_blur PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")

if(DERMIS_BUILD_TESTS)
    # Smoke run (label "bench"): a small size, two levels per variant, so it cannot rot; it
    # also checks that the three variants compute the same blur. A few seconds on llvmpipe.
    add_test(NAME BlurKernelBenchSmoke
             COMMAND dermis_bench_blur --sizes=128 --iterations=2)
    set_tests_properties(BlurKernelBenchSmoke PROPERTIES LABELS bench TIMEOUT 60)
endif()
