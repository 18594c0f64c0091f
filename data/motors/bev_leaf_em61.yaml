kind: motor
name: BEV traction motor (Nissan Leaf EM61-like, 80 kW)
source: >-
  Ratings: 2011-2012 Nissan Leaf EM61 permanent-magnet motor, 80 kW peak,
  280 N*m peak, 10390 rpm max (Nissan's published specifications; ORNL's
  benchmark of the 2012 Leaf, T. A. Burress, DOE Vehicle Technologies
  Annual Merit Review 2012, APE006). Envelope: constant torque 280 N*m,
  then constant power 80 kW (corner 2728 rpm) to 10390 rpm; the same for
  regeneration. Efficiency: the seed's Table 3.2 with torque axis scaled by
  280/220 and speed axis by 10390/7000, cell values unchanged (not the
  measured Leaf map). Inertia 0.043 kg*m^2 estimated from the Prius MG2's
  0.026 by geometric similarity (J proportional to torque^(5/3)). Spin loss
  0 (included in the map).
inertia_kgm2: 0.043
max_speed_rpm: 10390
max_torque:
  peak_torque_nm: 280
  max_power_kw: 80
efficiency:
  note: >-
    Seed Table 3.2 scaled: speed x 10390/7000, torque x 280/220.
  speed_rpm: [2078, 3117, 4156, 5195, 6234, 7273, 8312, 9351]
  torque_nm: [43.2727, 86.5455, 131.0909, 174.3636, 206.1818, 216.3636, 260.9091]
  efficiency_pct:
    - [94, 94, 92, 91, 89, 89, 89]
    - [95, 95, 94, 93, 92, 92, 91]
    - [94, 96, 95, 94, 94, 93, 93]
    - [94, 96, 96, 95, 94, 94, 94]
    - [94, 96, 96, 96, 95, 95, 94]
    - [93, 96, 97, 96, 96, 96, 95]
    - [93, 96, 96, 96, 96, 96, 96]
    - [93, 96, 96, 96, 96, 96, 96]
