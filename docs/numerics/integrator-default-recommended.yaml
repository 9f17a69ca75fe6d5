scene: integrator-default
tolerance: 0.01
within_tolerance: false
estimated_error: nan
error_bound: nan
dt:
  found: false
  case: dt-gear5-0.2
  integrator: gear5
  setting: 0.2
  dt: 0.015
  t0: 2000
  particles: 400
  error: 0.02076582827395691
  error_bound: 0.05998842998257785
  wall_time_s: 1202.059966052
  cost_s: 1283.8277387747382
t0:
  found: false
  case: t0-x4
  integrator: gear5
  setting: 4
  dt: 0.05
  t0: 8000
  particles: 400
  error: 0.18601449240113127
  error_bound: 0.24666408645662596
  wall_time_s: 2631.0289539299997
  cost_s: 1535.6155046211757
N:
  found: false
statistical:
  M_R: {counted: true, value: 336.51793283371853, rel_cycle_error: 0.0018406599882119104, rel_replica_error: 0.00719913046471097}
  zeta: {counted: true, value: 0.3083576305151355, rel_cycle_error: 0.0018680866694153737, rel_replica_error: 0.023090301624215232}
  B_L: {counted: true, value: 0.011170367280014441, rel_cycle_error: 0.006901561020545818, rel_replica_error: 0.003966888544983367}
  B_U: {counted: true, value: 0.014768760943921825, rel_cycle_error: 0.0059886498317594265, rel_replica_error: 0.09505848459800374}
  A_H_fit: {counted: true, value: 1.1862827974413523e-05, rel_cycle_error: 0.0016957139851676334, rel_replica_error: 0.050759564573380565}
  strain_rate: {counted: true, value: 1.4417872077060659e-06, rel_cycle_error: 0.02116576935720683, rel_replica_error: 1.1312458953550109}
