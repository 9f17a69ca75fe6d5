# The packing at the start of the first loading stage came from a shared compression
# (docs/sweeps.md, "Shared compressions"): the results are those of the run done alone.
key: ebe5e3ba12cf4a70
entry: /work/runs/tl_pi_low/compressions/ebe5e3ba12cf4a70.bin
shared_stages: 1
computed: false  # true: computed for this run; false: read from the cache
wall_time_s: 15.653300824  # the compression's own, counted in summary.yaml run.wall_time_s
