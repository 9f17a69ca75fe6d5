scene: integrator-large-dsigma
tolerance: 0.01
within_tolerance: false
estimated_error: nan
error_bound: nan
dt:
  found: false
  case: dt-verlet-0.2
  integrator: verlet
  setting: 0.2
  dt: 0.1
  t0: 2000
  particles: 400
  error: 0.04544489126248149
  error_bound: 0.13133519886227513
  wall_time_s: 30.563365995
  cost_s: 32.91391318147017
t0:
  found: false
  case: t0-x4
  integrator: gear5
  setting: 4
  dt: 0.05
  t0: 8000
  particles: 400
  error: 0.15613312880813449
  error_bound: 0.1855530999366707
  wall_time_s: 201.547322915
  cost_s: 207.79614712958994
N:
  found: false
statistical:
  M_R: {counted: true, value: 196.4631306051378, rel_cycle_error: 0.010396014902416489, rel_replica_error: 0.1814535101994509}
  zeta: {counted: true, value: 0.6171968719881706, rel_cycle_error: 0.022451807378010516, rel_replica_error: 0.14450429008732388}
  B_L: {counted: true, value: 0.017635260592059145, rel_cycle_error: 0.024625688110388396, rel_replica_error: 0.20863891945629615}
  B_U: {counted: true, value: 0.027923917296009293, rel_cycle_error: 0.029831256960910112, rel_replica_error: 0.021972594910472338}
  A_H_fit: {counted: true, value: 0.00020501630049630796, rel_cycle_error: 0.023448072021867983, rel_replica_error: 0.07703792502121912}
  strain_rate: {counted: true, value: 0.00015791656555812244, rel_cycle_error: 0.028155665539745352, rel_replica_error: 0.8082653337247728}
