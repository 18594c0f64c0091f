kind: vehicle
name: corpus power split
architecture: power_split
body:
  mass_kg: 1635
  cd: 0.306
  frontal_area_m2: 2.22
  crr: 0.0064
driveline:
  ratio: 3.267
  efficiency: 0.98
  wheel_radius_m: 0.3175
brakes:
  max_torque_nm: 6000
engine: @DATA@/engines/prius_2zr_fxe_1p8.yaml
generator: @DATA@/motors/prius_mg1.yaml
motor: @DATA@/motors/prius_mg2.yaml
ecvt: @DATA@/ecvt/prius_like.yaml
store: @DATA@/batteries/seed_table33.yaml
store_cells: {n_series: 41, n_parallel: 2}
soc_initial: 0.60
soc_min: 0.40
soc_max: 0.80
ems:
  strategy: dp
  dp_soc_points: 100000
