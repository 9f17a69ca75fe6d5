# The packing at the start of the first loading stage came from a shared compression
# (docs/sweeps.md, "Shared compressions"): the results are those of the run done alone.
key: 7fd2bd42d597cb36
entry: /work/runs/paper-study/fig9a/runs/compressions/7fd2bd42d597cb36.bin
shared_stages: 1
computed: true  # true: computed for this run; false: read from the cache
wall_time_s: 5.865291727  # the compression's own, counted in summary.yaml run.wall_time_s
