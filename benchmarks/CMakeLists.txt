# benchmarks: table1, scaling, detect timing
