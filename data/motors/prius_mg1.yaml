kind: motor
name: Prius-like MG1 (2010 Prius, Gen 3)
source: >-
  Ratings: 2010 Toyota Prius MG1 about 42 kW, 10000 rpm max (ORNL/TM-2010/253,
  Burress et al. 2011, and Toyota's published figures). Its peak torque is
  not among those figures: assumed 110.3 N*m, from giving MG1 the seed
  motor's corner-to-max-speed ratio 80/220 (corner 3636 rpm, 110.3 N*m *
  3636 rpm = 42 kW). Envelope: constant torque then constant power 42 kW to
  10000 rpm; the same for regeneration (MG1 mostly generates). Efficiency:
  the seed's Table 3.2 with torque axis scaled by 110.3/220 and speed axis
  by 10000/7000, cell values unchanged (not a measured MG1 map). Inertia
  0.009 kg*m^2 estimated from MG2's 0.026 by geometric similarity (rotor
  volume proportional to torque, J proportional to volume^(5/3)). Spin loss
  0 (included in the map).
inertia_kgm2: 0.009
max_speed_rpm: 10000
max_torque:
  peak_torque_nm: 110.3
  max_power_kw: 42
efficiency:
  note: >-
    Seed Table 3.2 scaled: speed x 10000/7000, torque x 110.3/220.
  speed_rpm: [2000, 3000, 4000, 5000, 6000, 7000, 8000, 9000]
  torque_nm: [17.0464, 34.0927, 51.6405, 68.6868, 81.2209, 85.2318, 102.7795]
  efficiency_pct:
    - [94, 94, 92, 91, 89, 89, 89]
    - [95, 95, 94, 93, 92, 92, 91]
    - [94, 96, 95, 94, 94, 93, 93]
    - [94, 96, 96, 95, 94, 94, 94]
    - [94, 96, 96, 96, 95, 95, 94]
    - [93, 96, 97, 96, 96, 96, 95]
    - [93, 96, 96, 96, 96, 96, 96]
    - [93, 96, 96, 96, 96, 96, 96]
