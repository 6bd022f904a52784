# remesh benchmarks (partition_benchmark: owned by the partition work; table1: lead)
