kind: chemistry
name: nca
description: "Li-ion, LiNi0.8Co0.15Al0.05O2 cathode (layered), graphite anode"
source: >-
  Cell ranges: seed Table 2.5 (Li-ion cell for HEV/EV applications; the same table for every Li-ion cathode): 'cell' = HEV column, 'cell_ev' = EV column; self-discharge '<5 / <3 %/month' stored as min 0. Nominal voltage ~3.75 V (Table 2.5). Cathode: seed Table 2.3. OCV curve and voltage limits: see ocv.source / limits.source.
cell:
  note: "Table 2.5, HEV column"
  specific_energy_wh_kg: {min: 50, max: 100}
  energy_density_wh_l: {min: 70, max: 200}
  specific_power_w_kg: {min: 1000, max: 4500}
  power_density_w_l: {min: 2000, max: 9000}
  round_trip_pct: {min: 92, max: 97}
  self_discharge_pct_month: {min: 0, max: 5}
  cycle_life: {min: 2000, max: 4000}
  pe_ratio_per_h: {min: 25, max: 50}
  nominal_voltage_v: 3.75
cell_ev:
  note: "Table 2.5, EV column"
  specific_energy_wh_kg: {min: 150, max: 230}
  energy_density_wh_l: {min: 250, max: 550}
  specific_power_w_kg: {min: 1000, max: 3000}
  power_density_w_l: {min: 2000, max: 4000}
  round_trip_pct: {min: 94, max: 98}
  self_discharge_pct_month: {min: 0, max: 3}
  cycle_life: {min: 1500, max: 3000}
  pe_ratio_per_h: {min: 10, max: 25}
  nominal_voltage_v: 3.75
cathode:
  compound: "LiNi0.8Co0.15Al0.05O2"
  structure: layered
  potential_v: 4
  specific_capacity_mah_g: {min: 180, max: 200}
  specific_energy_wh_kg: {min: 700, max: 760}
limits:
  source: "representative Li-ion cell limits for this cathode (manufacturer-style cut-off and charge voltages), not from the seed"
  v_min_v: 2.7
  v_max_v: 4.25
ocv:
  source: "representative, read off Fig. 2.13 of the seed (OCV vs SOC by cathode); not measured data"
  out_of_range: clamp
  soc_pct:   [0, 5, 10, 20, 30, 40, 50, 60, 70, 80, 90, 95, 100]
  voltage_v: [3.00, 3.25, 3.40, 3.52, 3.60, 3.66, 3.72, 3.80, 3.88, 3.97, 4.06, 4.11, 4.18]
