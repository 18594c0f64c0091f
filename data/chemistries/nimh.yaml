kind: chemistry
name: nimh
description: "Nickel-metal hydride cell (Section 2.3.2.2)"
source: >-
  Cell ranges: seed Table 2.2 (NiMH cell; 'energy density 60-80 Wh/kg' stored as specific energy, '160-200 Wh/L' as energy density, per MODELS.md section 1). Voltage limits and OCV curve: representative values, not from the seed.
cell:
  note: "Table 2.2"
  specific_energy_wh_kg: {min: 60, max: 80}
  energy_density_wh_l: {min: 160, max: 200}
  specific_power_w_kg: {min: 240, max: 300}
  round_trip_pct: {min: 75, max: 95}
  self_discharge_pct_month: {min: 10, max: 20}
  cycle_life: {min: 800, max: 1000}
  nominal_voltage_v: 1.2
limits:
  source: "representative NiMH limits (1.0 V discharge cut-off, 1.5 V charge), not from the seed"
  v_min_v: 1
  v_max_v: 1.5
ocv:
  source: "representative, not in Fig. 2.13 (Li-ion only): NiMH OCV flat around 1.3 V with steeper ends, 1.2-1.4 V (MODELS.md window)"
  out_of_range: clamp
  soc_pct:   [0, 5, 10, 20, 30, 40, 50, 60, 70, 80, 90, 95, 100]
  voltage_v: [1.20, 1.25, 1.27, 1.29, 1.30, 1.31, 1.32, 1.33, 1.34, 1.35, 1.37, 1.38, 1.40]
