kind: engine
name: corpus engine (2.0 L gasoline, Willans line, NOx map)
fuel: gasoline
displacement_l: 1.999
inertia_kg_m2: 0.18
idle_speed_rpm: 750
firing_speed_rpm: 300
stall_speed_rpm: 250
max_speed_rpm: 6500
accessories:
  speed_rpm: [0, 800]
  power_w: [0, 500]
max_torque:
  speed_rpm: [1000, 2000, 3000, 4500, 5000, 6000, 6500]
  torque_nm: [140, 165, 175, 185, 182, 170.3, 150]
fuel_model: willans
willans:
  peak_brake_efficiency: 0.35
  fmep_bar: [0.97, 0.15, 0.05]
thermal:
  capacity_kj_per_k: 60
  coolant_fraction: 0.30
  ua_w_per_k: 10
  thermostat_c: 90
governor:
  kp: 4
  ki: 0.01
  kd: 0.001
  sample_time_s: 0.01
  feedforward: true
emissions:
  limit_g_per_km: {co: 1.0, hc: 0.10, pm: 0.0045}
  reference_fuel_l_per_100km: 7.0
  map:
    nox:
      torque_nm: [0, 100, 185]
      speed_rpm: [750, 3000, 6500]
      g_s:
        - [~, 0.0005, 0.001]
        - [0.001, 0.004, 0.01]
        - [0.002, 0.006, 0.015]
