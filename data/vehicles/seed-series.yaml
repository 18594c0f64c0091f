# The seed's series HEV of Examples 3.3 (UDDS fuel) and 3.4 (US06 bus current).
kind: vehicle
name: seed-series
architecture: series
source: >-
  The seed (Liu 2017, Examples 3.3 and 3.4) names the components but not the
  vehicle. Components: the 1.8 L 85 kW diesel of Table 3.1 / Example 3.1
  (data/engines/seed_diesel_1p8.yaml), the Table 3.2 / Fig. 3.16 motor as
  traction motor (data/motors/seed_table32.yaml, Example 3.4) and, as a
  documented choice, the same machine as the engine's generator (geared
  1.5:1 so the engine's 1600-3400 rpm band sits in the map's efficient
  2400-5100 rpm region); the Table 3.3 cells (data/batteries/seed_table33.yaml)
  re-arranged 104s2p so the bus sits near Example 3.4's 375 V (3.6 V per
  cell at 50 % SOC -> 375 V) with 8.8 A*h (about 3.3 kWh). Vehicle (documented
  choice, docs/vehicles.md): a mid-size car whose motor-shaft demand over
  UDDS spans the -20...+40 kW of Fig. 3.9: test mass 1500 kg, Cd 0.30,
  A 2.2 m^2, Crr 0.009 (round mid-size values, between FASTSim's Optima and
  Prius rows in ../shared/reference-vehicles), wheel radius 0.30 m, wheel
  inertia 4 x 0.8 kg*m^2 (FASTSim's 0.815 per wheel), single reduction
  3.5:1 (the lowest ratio with which the 220 N*m motor follows UDDS's
  1.47 m/s^2 launches; US06's 129 km/h then turns it at 4000 rpm, Fig. 3.14
  shows about 3500 rpm), efficiency 0.97. Accessories 300 W electrical (FASTSim's
  Prius row: 0.3 kW aux). Energy management and operating line, the
  Example 3.3 reproduction (docs/vehicles.md): Fig. 3.9 is "the power demand
  on the engine shaft", negative values included, i.e. the seed's engine
  follows the demand all cycle long; so the strategy is a power follower
  that never stops the engine (thresholds -1000 kW; SOC feedback 2 kW per
  1 % SOC, engine at zero power while the demand is negative). Fig. 3.10's
  curve did not survive the text extraction (only its axes, 700-2700 rpm
  over 0-45 kW), so the operating line is a CALIBRATION, not a reading: a
  straight line from 2500 rpm at zero power to 2700 rpm at 45 kW, chosen so
  that the result lands near the seed's figure; with Table 3.1 it gives
  9.23 L/100 km on UDDS (+4 % vs the seed's 8.85; 9.13 charge-balanced).
  That fuel figure is therefore the calibration's, not a prediction, and no
  test asserts it. With the best-BSFC line derived from Table 3.1 (the
  fuel-optimal speed for each power; `hevsim example 3.3` runs it too) the
  same strategy gives 2.96 L/100 km (2.89 SOC-corrected) and the
  thermostat 2.22 (1.97), because Table 3.1 implies brake efficiencies up
  to 58 % (no real diesel exceeds about 45 %).
body:
  mass_kg: 1500
  cd: 0.30
  frontal_area_m2: 2.2
  crr: 0.009
  air_density_kg_per_m3: 1.2
driveline:
  ratio: 3.5
  efficiency: 0.97
  wheel_radius_m: 0.30
  wheel_inertia_kgm2: 3.2
brakes:
  max_torque_nm: 6000
  blending: series
  regen_fade_speed_kmh: 5
engine: ../engines/seed_diesel_1p8.yaml
generator: ../motors/seed_table32.yaml
generator_ratio: 1.5
motor: ../motors/seed_table32.yaml
motor_ratio: 1.0
store: ../batteries/seed_table33.yaml
store_cells: {n_series: 104, n_parallel: 2}
accessory_power_w: 300
soc_initial: 0.60
soc_min: 0.30
soc_max: 0.80
ambient_temp_c: 25
operating_line:         # calibration of Fig. 3.10 (see source); clamped outside
  power_kw: [0, 45]
  speed_rpm: [2500, 2700]
  out_of_range: clamp
ems:
  strategy: power_follower
  soc_target: 0.60
  soc_low: 0.50         # also the thermostat's band (--ems thermostat)
  soc_high: 0.80
  p_min_kw: 0           # engine at zero power while the demand is negative
  p_on_threshold_kw: -1000   # never off: the engine follows the demand (Fig. 3.9)
  p_off_threshold_kw: -1000
  k_soc_kw: 200         # 2 kW per 1 % SOC below target
  p_on_kw: 0            # thermostat power: best efficiency on the line
  t_min_on_s: 10
  ecms_s0: 2.9          # --ems ecms: equivalence factor tuned to end UDDS at its start SOC (2.5 ends at 0.548)
