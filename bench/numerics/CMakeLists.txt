# numerics benchmarks (Google Benchmark).
skinsim_bench(dense_lu_bench SOURCES dense_lu_bench.cpp LIBS skinsim::numerics ${SKINSIM_SUNDIALS_LIBS})
