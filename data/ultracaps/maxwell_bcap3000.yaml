kind: ultracap
name: maxwell_bcap3000_48s
source: |
  Cell: Maxwell Technologies, "K2 Series Ultracapacitors" datasheet, document
  1015370.4 (BCAP3000 P270 K04): rated capacitance 3000 F, maximum ESR_DC
  (initial) 0.29 mOhm, rated voltage 2.70 V (absolute maximum 2.85 V),
  absolute maximum current 1900 A, maximum leakage current 5.2 mA at 25 degC
  (read here as R_leak = 2.7 V / 5.2 mA = 519 Ohm), typical mass 510 g;
  thermal resistance case-to-ambient 3.2 degC/W and thermal capacitance
  600 J/degC (K2 2.7 V series datasheet): h = 1/3.2 W/K and c = 600/0.51 J/(kg K)
  per cell. Volume not given here (0 = unknown).
  Pack: 48 cells in series (129.6 V rated), chosen to sit on the same ~150 V
  bus as the Table 3.3 battery; usable window V_rated/2 .. V_rated (75 % of
  the stored energy) - a common design choice, not a datasheet value.
cell:
  capacitance_f: 3000
  esr_mohm: 0.29
  leakage_current_ma: 5.2
  v_rated_v: 2.7
  v_min_v: 1.35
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
