# Benchmarks (not tests): see bench/README.md. `make bench` runs ./build/bench/dem_bench.
add_executable(dem_bench dem_bench.cc)
target_link_libraries(dem_bench PRIVATE dem)
ratchet_warnings(dem_bench)
