# Google Benchmark targets (built only when the library is found; see the top level).
add_executable(tracker_benchmark tracker_benchmark.cc)
target_link_libraries(tracker_benchmark PRIVATE handtrack::tracker handtrack::datasets handtrack::synth
                                        benchmark::benchmark)
