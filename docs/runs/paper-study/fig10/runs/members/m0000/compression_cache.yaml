# The packing at the start of the first loading stage came from a shared compression
# (docs/sweeps.md, "Shared compressions"): the results are those of the run done alone.
key: a86e750d277a2100
entry: /work/runs/paper-study/fig10/runs/compressions/a86e750d277a2100.bin
shared_stages: 1
computed: true  # true: computed for this run; false: read from the cache
wall_time_s: 2.914555996  # the compression's own, counted in summary.yaml run.wall_time_s
