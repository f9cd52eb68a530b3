# Benchmarks (Google Benchmark).  Not tests: run by hand (docs/results.md gives the commands).  A
# one-iteration smoke run keeps them working (label bench).
add_executable(csgm_bench_model bench_model.cpp)
target_link_libraries(csgm_bench_model PRIVATE csgm_model csgm_test_support benchmark::benchmark
                      opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d)
add_test(NAME BenchSmoke.Model COMMAND csgm_bench_model --benchmark_min_time=0.001 --benchmark_filter=BM_Model/default)
add_test(NAME BenchSmoke.ModelFirstFrame COMMAND csgm_bench_model --benchmark_min_time=0.001 --benchmark_filter=BM_ModelFirstFrame/default)
set_tests_properties(BenchSmoke.Model BenchSmoke.ModelFirstFrame PROPERTIES LABELS bench)
