kind: chemistry
name: lmn
description: "Li-ion, LiMn1.5Ni0.5O4 high-voltage spinel cathode, graphite anode"
source: >-
  Cell ranges: seed Table 2.5 (Li-ion cell for HEV/EV applications; the same table for every Li-ion cathode): 'cell' = HEV column, 'cell_ev' = EV column; self-discharge '<5 / <3 %/month' stored as min 0. Nominal voltage ~3.75 V (Table 2.5) except as noted in cell.note. Cathode: seed Table 2.3. OCV curve and voltage limits: see ocv.source / limits.source.
cell:
  note: "Table 2.5, HEV column; nominal voltage: LMN is the exception to Table 2.5's ~3.75 V: its plateau sits near the cathode's 4.7 V vs Li (Table 2.3) less ~0.1 V for graphite, so 4.6 V (derived, not a table value)"
  specific_energy_wh_kg: {min: 50, max: 100}
  energy_density_wh_l: {min: 70, max: 200}
  specific_power_w_kg: {min: 1000, max: 4500}
  power_density_w_l: {min: 2000, max: 9000}
  round_trip_pct: {min: 92, max: 97}
  self_discharge_pct_month: {min: 0, max: 5}
  cycle_life: {min: 2000, max: 4000}
  pe_ratio_per_h: {min: 25, max: 50}
  nominal_voltage_v: 4.6
cell_ev:
  note: "Table 2.5, EV column; nominal voltage as in cell"
  specific_energy_wh_kg: {min: 150, max: 230}
  energy_density_wh_l: {min: 250, max: 550}
  specific_power_w_kg: {min: 1000, max: 3000}
  power_density_w_l: {min: 2000, max: 4000}
  round_trip_pct: {min: 94, max: 98}
  self_discharge_pct_month: {min: 0, max: 3}
  cycle_life: {min: 1500, max: 3000}
  pe_ratio_per_h: {min: 10, max: 25}
  nominal_voltage_v: 4.6
cathode:
  compound: "LiMn1.5Ni0.5O4"
  structure: spinel
  potential_v: 4.7
  specific_capacity_mah_g: {min: 100, max: 120}
  specific_energy_wh_kg: {min: 460, max: 520}
limits:
  source: "representative Li-ion cell limits for this cathode (manufacturer-style cut-off and charge voltages), not from the seed"
  v_min_v: 3.5
  v_max_v: 4.9
ocv:
  source: "representative, not in Fig. 2.13: high-voltage spinel plateau near 4.6-4.7 V, from Table 2.3's 4.7 V average potential vs Li minus ~0.1 V for the graphite anode"
  out_of_range: clamp
  soc_pct:   [0, 5, 10, 20, 30, 40, 50, 60, 70, 80, 90, 95, 100]
  voltage_v: [3.80, 4.30, 4.50, 4.57, 4.60, 4.62, 4.63, 4.64, 4.65, 4.67, 4.70, 4.73, 4.78]
