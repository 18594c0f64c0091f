kind: ultracap
name: corpus ultracap
cell:
  capacitance_f: 3000
  esr_mohm: 0.29
  leakage_current_ma: 5.2
  v_rated_v: 2.7
  v_min_v: 3.0
  i_max_a: 1900
  mass_kg: 0.51
pack:
  n_series: 48
  n_parallel: 1
  extra_mass_kg: 0
thermal:
  specific_heat_j_kgk: 1176.47
  h_w_k: 15.0
  coolant_temp_c: 25
