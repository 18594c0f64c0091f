kind: battery
name: corpus battery (the seed's Table 3.3 pack)
n_series: 40
n_parallel: 1
capacity_ah: 0
tables:
  level: pack
  soc_pct: [0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100]
  temp_c: [25]
  out_of_range: clamp
  v_oc_v: [106.24, 116.36, 125.04, 132.44, 138.72, 144.04, 148.6, 152.52, 155.96, 159.08, 162.08]
  r_ohm_chg_ohm: [0.0988, 0.0944, 0.0904, 0.0876, 0.0852, 0.0836, 0.0820, 0.0812, 0.0804, 0.0800, 0.0792]
  r_ohm_dis_ohm: [0.1128, 0.1024, 0.0956, 0.0916, 0.0888, 0.0868, 0.0852, 0.0836, 0.0824, 0.0816, 0.082]
  r_dyn_chg_ohm: [0.8488, 0.7076, 0.5852, 0.4816, 0.3956, 0.3276, 0.2764, 0.2420, 0.2240, 0.2220, 0.2356]
  r_dyn_dis_ohm: [0.4396, 0.4280, 0.3904, 0.3408, 0.2892, 0.2436, 0.2088, 0.1856, 0.1724, 0.1652, 0.156]
  c_dyn_chg_f: [73.6, 86.1, 97.6, 108.0, 117.5, 125.7, 132.9, 139.0, 143.9, 147.6, 150.1]
  c_dyn_dis_f: [43.8, 63.8, 80.5, 94.3, 105.5, 114.7, 122.0, 128.0, 132.9, 137.2, 141.2]
  coulombic_efficiency: 1.0
limits:
  v_cell_min_v: 2.5
  v_cell_max_v: 4.2
  i_cell_max_chg_a: 200
  i_cell_max_dis_a: 200
  soc_min_pct: 0
  soc_max_pct: 100
mass:
  cell_mass_kg: 0.25
  extra_mass_kg: 0
thermal:
  specific_heat_j_kgk: 1000
  h_w_k: 10
  coolant_temp_c: 25
  d_entropy_j_molk: 0
