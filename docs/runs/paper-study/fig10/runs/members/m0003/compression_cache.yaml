# The packing at the start of the first loading stage came from a shared compression
# (docs/sweeps.md, "Shared compressions"): the results are those of the run done alone.
key: 4c26cdc89913bc15
entry: /work/runs/paper-study/fig10/runs/compressions/4c26cdc89913bc15.bin
shared_stages: 1
computed: true  # true: computed for this run; false: read from the cache
wall_time_s: 2.262228947  # the compression's own, counted in summary.yaml run.wall_time_s
