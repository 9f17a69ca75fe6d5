# The packing at the start of the first loading stage came from a shared compression
# (docs/sweeps.md, "Shared compressions"): the results are those of the run done alone.
key: ea44094a6e4ed295
entry: /work/runs/paper-study/fig10/runs/compressions/ea44094a6e4ed295.bin
shared_stages: 1
computed: true  # true: computed for this run; false: read from the cache
wall_time_s: 2.310213633  # the compression's own, counted in summary.yaml run.wall_time_s
