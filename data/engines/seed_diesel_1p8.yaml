# The seed's 1.8 L, 85 kW diesel (Examples 3.1-3.3, Table 3.1).
# Same values as hev_engine_def_default(); every choice is explained in docs/engine.md.
kind: engine
name: seed_diesel_1p8
source: >
  Seed Section 3.1 (W. Liu, Hybrid Electric Vehicle System Modeling and Control,
  2nd ed., 2017): Example 3.1 (displacement, inertia, firing speed, Eq. 3.20
  closed-throttle torque, 500 W accessory of Fig. 3.6(a)), Example 3.2 (idle
  770 rpm, PID gains), Table 3.1 (fuel map, verbatim). Documented choices of
  this project (docs/engine.md): max speed 4500 rpm, max-torque curve after
  Ford's 1.8 Duratorq TDCi 115 PS rating, stall speed, emission indices from
  the Euro 4 limits, cold-start factors, coolant warm-up parameters.
fuel: diesel                 # GREET preset: 0.8366 kg/L, 42.79 MJ/kg, 86.5 % C
displacement_l: 1.8          # Example 3.1
inertia_kg_m2: 0.2           # Example 3.1
idle_speed_rpm: 770          # Example 3.2
firing_speed_rpm: 350        # Example 3.1
stall_speed_rpm: 250         # documented choice: below the firing speed
max_speed_rpm: 4500          # documented choice (MODELS.md: omega_max not printed)

closed_throttle:             # Eq. 3.20 at room temperature, as retarding magnitudes
  temp_c: [20]
  static_nm: [30]            # alpha1*d: the printed "30 delta(t)" (breakaway threshold)
  coulomb_nm: [17.27]        # alpha2
  viscous_nm: [28.99]        # alpha3 (times w/w_max)
  compression_nm: [98.63]    # alpha4 (times (w/w_max)^2)

accessories:                 # Fig. 3.6(a): 0 -> 500 W over 0..800 rpm, 500 W above
  speed_rpm: [0, 800]
  power_w: [0, 500]
  out_of_range: clamp

max_torque:                  # documented choice; rated points: Ford 1.8 TDCi 115 PS
  source: >
    85 kW @ 3700 rpm (219.4 N*m = 85 kW / 387.5 rad/s) and 280 N*m @ 1850-2000 rpm
    are the published rating of the Ford 1.8 Duratorq TDCi 115 PS; 100 N*m at
    600 rpm is a naturally aspirated level (bmep 7 bar: 7e5 Pa * 1.8e-3 m^3 / 4 pi);
    the other points are a typical turbo-diesel shape (boost build-up 1000-1500 rpm,
    power roll-off to the 4500 rpm limit).
  speed_rpm: [600, 1000, 1250, 1500, 1850, 2000, 2500, 3000, 3700, 4000, 4500]
  torque_nm: [100, 140, 200, 250, 280, 280, 265, 245, 219.4, 195, 150]
  out_of_range: clamp

fuel_model: table
fuel_map:                    # Table 3.1 verbatim, mL/s
  note: >
    The seed prints rows 30 and 35 kW blank and only 9 values in the 20 and 25 kW
    rows: the missing cell is 1600 rpm (infeasible, ~). Above 25 kW the power axis
    is extrapolated linearly from the 20 and 25 kW rows (constant marginal fuel per
    kW); below 1600 and above 3400 rpm the speed axis is clamped.
  power_kw: [0, 5, 10, 15, 20, 25]
  speed_rpm: [1600, 1800, 2000, 2200, 2400, 2600, 2800, 3000, 3200, 3400]
  fuel_ml_s:
    - [0.092, 0.183, 0.183, 0.366, 0.366, 0.801, 0.801, 0.985, 1.076, 1.168]
    - [0.275, 0.275, 0.366, 0.710, 0.710, 0.985, 1.076, 1.168, 1.259, 1.420]
    - [0.527, 0.527, 0.618, 0.893, 0.893, 1.214, 1.351, 1.420, 1.511, 1.649]
    - [0.710, 0.710, 0.801, 1.168, 1.168, 1.466, 1.603, 1.695, 1.786, 1.878]
    - [~,     1.076, 1.076, 1.466, 1.420, 1.786, 1.878, 1.992, 2.084, 2.153]
    - [~,     1.351, 1.420, 1.695, 1.786, 2.153, 2.198, 2.290, 2.359, 2.404]
  x_out_of_range: extrapolate
  y_out_of_range: clamp

emissions:
  source: >
    Representative engine-out values, NOT from the seed (it only plots the idea):
    the emission index of each species is the Euro 4 diesel passenger-car limit
    (Directive 98/69/EC stage B: CO 0.50, HC+NOx 0.30, NOx 0.25, PM 0.025 g/km;
    HC = 0.30 - 0.25) divided by the fuel mass per km of a car using 5.4 L/100 km
    (about the NEDC figure of a 1.8 TDCi Focus): an engine just at the limit.
  limit_g_per_km: {co: 0.50, hc: 0.05, nox: 0.25, pm: 0.025}
  reference_fuel_l_per_100km: 5.4
  temp_factor:               # lambda_x(T) vs coolant temperature (documented choice)
    source: >
      Representative cold-start multipliers of this project (docs/engine.md): fuel
      +20 % at 20 degC (friction, enrichment), CO and HC x3 before the oxidation
      catalyst lights off, NOx unchanged, PM x1.5; all 1 at the 90 degC thermostat.
    temp_c: [20, 50, 90]
    fuel: [1.20, 1.08, 1.0]
    co: [3.0, 1.6, 1.0]
    hc: [3.0, 1.6, 1.0]
    nox: [1.0, 1.0, 1.0]
    pm: [1.5, 1.2, 1.0]

thermal:                     # lumped coolant warm-up (documented choice, docs/engine.md)
  capacity_kj_per_k: 60      # ~6 kg coolant * 3.6 kJ/kgK + ~80 kg metal * 0.46 kJ/kgK
  coolant_fraction: 0.25     # share of fuel power into the coolant (Heywood Ch. 12 energy balance)
  ua_w_per_k: 10             # losses to ambient before the thermostat opens
  thermostat_c: 90

governor:                    # Example 3.2, Eq. 3.21 (e in rad/s, torque in N*m)
  kp: 4
  ki: 0.01
  kd: 0.001
  sample_time_s: 0.01
  feedforward: true          # tau_ref = tau_access + tau_cct of Eq. 3.8
