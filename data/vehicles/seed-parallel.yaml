# The seed's conceptual hybrid of Figs. 3.25-3.26: planetary device (clutch
# modes of Table 3.4) + torque converter + automatic gearbox. docs/powertrains.md.
kind: vehicle
name: seed-parallel
architecture: parallel
source: >-
  The seed (Liu 2017, Section 3.4, Figs. 3.25-3.26, Table 3.4) gives the
  layout and the equations, no vehicle. Components: engine = the 2.0 L
  107 kW port-injected gasoline SI engine (data/engines/si_2p0_conventional.yaml,
  sources there), a documented choice: with the seed's Table 3.1 diesel
  (engine: ../engines/si_2p0_conventional.yaml works too) the car needs only
  ~1.9 L/100 km on UDDS because Table 3.1 implies brake efficiencies up to
  58 % (see seed-series); motor on the sun = the seed's Table
  3.2 / Fig. 3.16 motor (data/motors/seed_table32.yaml, 220 N*m, 58.6 kW,
  7000 rpm); planetary = data/transmissions/planetary_seed.yaml (30/78
  teeth, Prius tooth counts, lossless as in the seed); torque converter =
  data/transmissions/tc_generic.yaml (stall torque ratio 2.0, K 140
  rpm/sqrt(N*m)); gearbox = ZF 6HP26 ratios (data/transmissions/at6.yaml);
  shift schedule = data/transmissions/shift_at6.yaml (its lock-up speed
  1100 rpm and coasting speed 650 rpm are the converter rules here). Store:
  the Table 3.3 cells re-arranged 104s2p (about 375 V, 8.8 A*h, 3.3 kWh),
  the same pack as seed-series (Example 3.4's 375 V bus). Vehicle body,
  wheels, brakes, accessories: the same mid-size car as
  data/vehicles/seed-series.yaml (1500 kg, Cd 0.30, A 2.2 m^2, Crr 0.009,
  wheel radius 0.30 m, wheel inertia 3.2 kg*m^2, 300 W accessories; sources
  there), so the two seed architectures compare like for like. Final drive
  3.7, efficiency 0.97: documented choice (docs/powertrains.md): in mode
  101 the set is a 1.385:1 overdrive (ring (N_S+N_R)/N_R times faster
  than the engine), so 3.7 (a usual FWD final drive ~2.7 x 1.385) puts the
  engine at 1630 rpm at 100 km/h in 6th and keeps the motor (2.6 x ring
  speed in EV mode) under its 7000 rpm up to about 110 km/h in 6th.
  Energy management: rule-based, electric below 50 km/h and 8 kW demand
  while SOC > 0.50, otherwise the engine follows the demand + 2 kW per 1 %
  SOC below 0.60 (documented choice).
body:
  mass_kg: 1500
  cd: 0.30
  frontal_area_m2: 2.2
  crr: 0.009
  air_density_kg_per_m3: 1.2
driveline:
  ratio: 3.7
  efficiency: 0.97
  wheel_radius_m: 0.30
  wheel_inertia_kgm2: 3.2
brakes:
  max_torque_nm: 6000
  blending: series
  regen_fade_speed_kmh: 5
engine: ../engines/si_2p0_conventional.yaml
motor: ../motors/seed_table32.yaml
planetary: ../transmissions/planetary_seed.yaml
torque_converter: ../transmissions/tc_generic.yaml
gearbox: ../transmissions/at6.yaml
shift: ../transmissions/shift_at6.yaml
store: ../batteries/seed_table33.yaml
store_cells: {n_series: 104, n_parallel: 2}
accessory_power_w: 300
soc_initial: 0.60
soc_min: 0.30
soc_max: 0.80
ambient_temp_c: 25
ems:
  strategy: rule
  soc_target: 0.60
  soc_low: 0.50
  soc_high: 0.75
  soc_ev_min: 0.50
  v_engine_on_kmh: 50
  p_on_threshold_kw: 8
  p_off_threshold_kw: 4
  p_min_kw: 0
  k_soc_kw: 200
  t_min_on_s: 5
