# The packing at the start of the first loading stage came from a shared compression
# (docs/sweeps.md, "Shared compressions"): the results are those of the run done alone.
key: a0d2a6efd7d6e546
entry: /work/runs/integrator-study/large_dsigma/compressions/a0d2a6efd7d6e546.bin
shared_stages: 1
computed: false  # true: computed for this run; false: read from the cache
wall_time_s: 3.819223819  # the compression's own, counted in summary.yaml run.wall_time_s
