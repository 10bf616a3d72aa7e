# Benchmarks of models/: the arm dynamics + servo real-time factor and the
# world / C-space queries.
skinsim_bench(arm_bench SOURCES arm_bench.cpp LIBS skinsim::models)
skinsim_bench(world_bench SOURCES world_bench.cpp LIBS skinsim::models)
