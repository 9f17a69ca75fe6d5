# The packing at the start of the first loading stage came from a shared compression
# (docs/sweeps.md, "Shared compressions"): the results are those of the run done alone.
key: 430ab1586707c534
entry: /work/runs/paper-study/fig9a_kn/runs/compressions/430ab1586707c534.bin
shared_stages: 1
computed: true  # true: computed for this run; false: read from the cache
wall_time_s: 3.201978639  # the compression's own, counted in summary.yaml run.wall_time_s
