study: paper
definition: /work/main/data/sweeps/paper
