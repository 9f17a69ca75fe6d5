# The packing at the start of the first loading stage came from a shared compression
# (docs/sweeps.md, "Shared compressions"): the results are those of the run done alone.
key: 0bf8cef4c1dbdf45
entry: /work/runs/tl_pi_low/compressions/0bf8cef4c1dbdf45.bin
shared_stages: 1
computed: true  # true: computed for this run; false: read from the cache
wall_time_s: 20.983168089  # the compression's own, counted in summary.yaml run.wall_time_s
