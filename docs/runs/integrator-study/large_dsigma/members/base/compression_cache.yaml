# The packing at the start of the first loading stage came from a shared compression
# (docs/sweeps.md, "Shared compressions"): the results are those of the run done alone.
key: 81ae1dea546a370d
entry: /work/runs/integrator-study/large_dsigma/compressions/81ae1dea546a370d.bin
shared_stages: 1
computed: true  # true: computed for this run; false: read from the cache
wall_time_s: 3.811725611  # the compression's own, counted in summary.yaml run.wall_time_s
