kind: vehicle
name: corpus bev
architecture: bev
body:
  mass_kg: 1600
  cd: 0.29
  frontal_area_m2: 2.27
  crr: 0.008
driveline:
  ratio: 7.94
  efficiency: 0.97
  wheel_radius_m: 0.315
brakes:
  max_torque_nm: 6000
motor: range_inertia_negative.yaml
store: @DATA@/batteries/seed_table33.yaml
store_cells: {n_series: 96, n_parallel: 15}
soc_initial: 0.9
soc_min: 0.05
soc_max: 0.95
ems:
  strategy: electric
