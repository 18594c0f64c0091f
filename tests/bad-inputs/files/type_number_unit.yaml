kind: motor
name: corpus motor (a small valid map)
inertia_kgm2: 0.04kg
max_speed_rpm: 9000
max_torque:
  peak_torque_nm: 250
  max_power_kw: 60
efficiency:
  speed_rpm: [1000, 3000, 6000, 9000]
  torque_nm: [50, 100, 200]
  efficiency_pct:
    - [90, 91, 89]
    - [93, 94, 92]
    - [94, 95, 93]
    - [92, 93, 91]
