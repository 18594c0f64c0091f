# Battery-electric baseline (Nissan Leaf-like).
kind: vehicle
name: bev
architecture: bev
source: >-
  A 2011-2012 Nissan Leaf-like car. Motor: data/motors/bev_leaf_em61.yaml
  (80 kW / 280 N*m EM61 ratings, seed Table 3.2 efficiencies scaled; sources
  there). Body: curb mass 1521 kg (Nissan's published 2011 curb weight) plus
  FASTSim's 136 kg cargo allowance (../shared/reference-vehicles, cargo_kg)
  = 1657 kg, rounded 1660 kg; Cd 0.29 (Nissan's published figure for the
  2011 Leaf); frontal area 2.27 m^2 (documented estimate: 0.85 x 1.77 m
  width x 1.55 m height); Crr 0.008 (FASTSim's Optima row); single
  reduction 7.94 (Leaf's published reduction gear ratio), wheel radius
  0.315 m (205/55 R16), wheel inertia 4 x 0.815 kg*m^2 (FASTSim). Pack: the
  seed's Table 3.3 cells (data/batteries/seed_table33.yaml) re-arranged
  96s15p: 346 V nominal (Leaf: 96 series cell groups, 360 V) and 66 A*h,
  about 23 kWh (Leaf: 24 kWh) - a documented scaling, not the Leaf's cells.
  Accessories 500 W (FASTSim's Optima row, aux_kw 0.5). Regen below 5 km/h
  fades out (brakes.h default).
body:
  mass_kg: 1660
  cd: 0.29
  frontal_area_m2: 2.27
  crr: 0.008
  air_density_kg_per_m3: 1.2
driveline:
  ratio: 7.94
  efficiency: 0.97
  wheel_radius_m: 0.315
  wheel_inertia_kgm2: 3.26
brakes:
  max_torque_nm: 6000
  blending: series
  regen_fade_speed_kmh: 5
motor: ../motors/bev_leaf_em61.yaml
store: ../batteries/seed_table33.yaml
store_cells: {n_series: 96, n_parallel: 15}
accessory_power_w: 500
soc_initial: 0.90
soc_min: 0.05
soc_max: 0.95
ambient_temp_c: 25
ems:
  strategy: electric
