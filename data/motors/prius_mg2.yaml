kind: motor
name: Prius-like MG2 (2010 Prius, Gen 3)
source: >-
  Ratings: 2010 Toyota Prius MG2 60 kW peak, 207 N*m peak, 13500 rpm max,
  as published by Toyota and in ORNL's benchmark report (T. A. Burress et
  al., "Evaluation of the 2010 Toyota Prius Hybrid Synergy Drive System",
  ORNL/TM-2010/253, March 2011). Envelope: constant torque 207 N*m, then
  constant power 60 kW (corner 2768 rpm) up to 13500 rpm; the same for
  regeneration. Efficiency: NOT the measured ORNL map; the seed's Table 3.2
  with its torque axis scaled by 207/220 and its speed axis by 13500/7000
  (peak-torque and max-speed ratios to the seed motor), cell values
  unchanged. Inertia 0.026 kg*m^2 is an estimate (solid steel cylinder of
  the rotor's size, about 160 mm OD x 51 mm stack: J = m*r^2/2), not a
  measurement. Spin loss 0 (included in the map).
inertia_kgm2: 0.026
max_speed_rpm: 13500
max_torque:
  peak_torque_nm: 207
  max_power_kw: 60
efficiency:
  note: >-
    Seed Table 3.2 scaled: speed x 13500/7000, torque x 207/220.
  speed_rpm: [2700, 4050, 5400, 6750, 8100, 9450, 10800, 12150]
  torque_nm: [31.9909, 63.9818, 96.9136, 128.9045, 152.4273, 159.9545, 192.8864]
  efficiency_pct:
    - [94, 94, 92, 91, 89, 89, 89]
    - [95, 95, 94, 93, 92, 92, 91]
    - [94, 96, 95, 94, 94, 93, 93]
    - [94, 96, 96, 95, 94, 94, 94]
    - [94, 96, 96, 96, 95, 95, 94]
    - [93, 96, 97, 96, 96, 96, 95]
    - [93, 96, 96, 96, 96, 96, 96]
    - [93, 96, 96, 96, 96, 96, 96]
