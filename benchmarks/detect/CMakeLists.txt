# detect benchmarks
