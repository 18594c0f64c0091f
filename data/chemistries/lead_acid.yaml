kind: chemistry
name: lead_acid
description: "Deep-cycle lead-acid cell (Section 2.3.2.1)"
source: >-
  Cell ranges: seed Table 2.1 (HEV/EV lead-acid cell; the seed's 'energy density 35-40 Wh/kg' is stored as specific energy and its 'specific energy 60-75 Wh/L' as energy density, per MODELS.md section 1). Voltage limits and OCV curve: representative values, not from the seed (see ocv.source, limits.source).
cell:
  note: "Table 2.1"
  specific_energy_wh_kg: {min: 35, max: 40}
  energy_density_wh_l: {min: 60, max: 75}
  specific_power_w_kg: {min: 150, max: 200}
  round_trip_pct: {min: 70, max: 90}
  self_discharge_pct_month: {min: 5, max: 15}
  cycle_life: {min: 500, max: 800}
  nominal_voltage_v: 2.1
limits:
  source: "representative lead-acid limits (1.75 V discharge cut-off, 2.45 V charge), not from the seed"
  v_min_v: 1.75
  v_max_v: 2.45
ocv:
  source: "representative, not in Fig. 2.13 (Li-ion only): lead-acid OCV is close to linear in SOC (OCV ~ 0.84 V + electrolyte specific gravity), 1.95 V empty to 2.15 V full (MODELS.md window)"
  out_of_range: clamp
  soc_pct:   [0, 5, 10, 20, 30, 40, 50, 60, 70, 80, 90, 95, 100]
  voltage_v: [1.95, 1.96, 1.97, 1.99, 2.01, 2.03, 2.05, 2.07, 2.09, 2.11, 2.13, 2.14, 2.15]
