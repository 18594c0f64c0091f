# Prius-like power-split HEV (one-mode input-split ECVT), docs/powertrains.md.
kind: vehicle
name: power-split
architecture: power_split
source: >-
  Vehicle: 2016 Toyota Prius Two FWD, FASTSim database row `selection` 36 in
  ../shared/reference-vehicles/fastsim_hev_params.csv (read in place, not
  copied): body.mass_kg = veh_override_kg 1635; body.cd = drag_coef 0.306;
  body.frontal_area_m2 = frontal_area_m2 2.22; body.crr = wheel_rr_coef
  0.0064; driveline.wheel_radius_m = wheel_radius_m 0.3175;
  driveline.wheel_inertia_kgm2 = wheel_inertia_kg_m2 0.815 x num_wheels 4 =
  3.26; driveline.efficiency = trans_eff 0.98; accessory_power_w = aux_kw
  1.05 kW, FASTSim's load for ALL accessories, drawn here from the bus; the
  engine drives none (the 2ZR-FXE in the Prius has no belts: electric water
  pump, A/C compressor and steering), so its file's engine-driven accessory
  power is 0 (it was 500 W, a double count; fixed, docs/powertrains.md);
  air density 1.2 kg/m^3 = FASTSim's constant (README there).
  soc_min/soc_max: a narrower window (0.40-0.80) than the row's 0.25/0.95,
  a documented choice for the seed's Li-ion cells. Driveline ratio 3.267 =
  the ECVT file's ring-to-wheel ratio (counter gears + final drive,
  ORNL/TM-2010/253, see data/ecvt/prius_like.yaml). Components: engine
  data/engines/prius_2zr_fxe_1p8.yaml (1.8 L Atkinson, 73 kW; FASTSim's row
  says fc_max_kw 71), MG1 data/motors/prius_mg1.yaml (42 kW), MG2
  data/motors/prius_mg2.yaml (60 kW; the row's mc_max_kw is 53), ECVT
  data/ecvt/prius_like.yaml (30/78 teeth, MG2 reduction 2.636). Store:
  the seed's Table 3.3 Li-ion cells (data/batteries/seed_table33.yaml,
  4.4 A*h, 3.6 V at 50 % SOC) re-arranged 41s2p: 41 x 2 x 4.4 A*h x 3.6 V =
  1.30 kWh at about 148 V, the energy of the 2010-2015 Prius NiMH pack
  (1.31 kWh, 201.6 V, Toyota); the Prius boosts its bus to 500-650 V, which
  is not modelled (the machines' maps are system-level). Brakes: series
  blending (regen first) fading below 8 km/h (documented choice).
  Energy management (documented choice, docs/powertrains.md), the ems keys
  below: rule-based, electric below 60 km/h (v_engine_on_kmh) while the
  demand is below 6 kW (p_on_threshold_kw; once the engine runs, below 3 kW,
  p_off_threshold_kw) and SOC > 0.50 (soc_ev_min); otherwise the engine
  follows the demand + 2 kW per 1 % SOC below 0.60 (k_soc_kw 200 per unit
  SOC, soc_target), at least 4 kW when on (p_min_kw), minimum on time 5 s
  (t_min_on_s). soc_low 0.50 / soc_high 0.75 are read by no strategy a
  power-split car can run (rule, ecms, dp: thermostat and power follower are
  series only); they are kept as the file's stated band.
body:
  mass_kg: 1635
  cd: 0.306
  frontal_area_m2: 2.22
  crr: 0.0064
  air_density_kg_per_m3: 1.2
driveline:
  ratio: 3.267
  efficiency: 0.98
  wheel_radius_m: 0.3175
  wheel_inertia_kgm2: 3.26
brakes:
  max_torque_nm: 6000
  blending: series
  regen_fade_speed_kmh: 8
engine: ../engines/prius_2zr_fxe_1p8.yaml
generator: ../motors/prius_mg1.yaml
motor: ../motors/prius_mg2.yaml
ecvt: ../ecvt/prius_like.yaml
store: ../batteries/seed_table33.yaml
store_cells: {n_series: 41, n_parallel: 2}
accessory_power_w: 1050
soc_initial: 0.60
soc_min: 0.40
soc_max: 0.80
ambient_temp_c: 25
ems:
  strategy: rule
  soc_target: 0.60
  soc_low: 0.50
  soc_high: 0.75
  soc_ev_min: 0.50
  v_engine_on_kmh: 60
  p_on_threshold_kw: 6
  p_off_threshold_kw: 3
  p_min_kw: 4
  k_soc_kw: 200
  t_min_on_s: 5
