# Google Benchmark targets
