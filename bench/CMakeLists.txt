# Benchmarks (not tests): see bench/README.md. `make bench` runs ./build/bench/dem_bench.
add_executable(dem_bench dem_bench.cc)
target_link_libraries(dem_bench PRIVATE dem)
ratchet_warnings(dem_bench)

# The CPU cost of one converged cycle, old numerics against new (bench/README.md, issue 14).
add_executable(cycle_cost cycle_cost.cc)
target_link_libraries(cycle_cost PRIVATE dem_biaxial)
ratchet_warnings(cycle_cost)
