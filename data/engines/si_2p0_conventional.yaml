# Conventional 2.0 L port-injected gasoline engine (Ford Duratec 20 class), for
# conventional-vehicle baselines. Fuel map from a Willans-line model computed by
# the loader; docs/engine.md gives every formula.
kind: engine
name: si_2p0_conventional
source: >
  Ratings: Ford's published figures for the 2.0 Duratec (2005 Focus, 145 PS):
  107 kW at 6000 rpm, 185 N*m at 4500 rpm, 1999 cm^3. Peak brake thermal
  efficiency 35 %: a typical value for a naturally aspirated port-injected SI
  engine of that period (documented choice). Friction mep: Heywood, Internal
  Combustion Engine Fundamentals (1988), Eq. 13.15 (845 cm^3 - 2.0 L SI engines).
fuel: gasoline
displacement_l: 1.999
inertia_kg_m2: 0.18          # documented choice: crank + dual-mass-free flywheel of a manual car
idle_speed_rpm: 750          # typical warm idle of such an engine
firing_speed_rpm: 300        # documented choice: starters crank SI engines at ~150-300 rpm
stall_speed_rpm: 250
max_speed_rpm: 6500          # documented choice: rev limit above the 6000 rpm rated speed

accessories:
  speed_rpm: [0, 800]
  power_w: [0, 500]

max_torque:
  source: >
    185 N*m at 4500 rpm and 107 kW at 6000 rpm (170.3 N*m) from the rating; 140 N*m
    at 1000 rpm (bmep 8.8 bar) and the rest a typical naturally aspirated shape.
  speed_rpm: [1000, 2000, 3000, 4500, 5000, 6000, 6500]
  torque_nm: [140, 165, 175, 185, 182, 170.3, 150]

fuel_model: willans
willans:
  peak_brake_efficiency: 0.35  # eta_i comes out 0.394 with this friction (best point: idle speed, full load)
  fmep_bar: [0.97, 0.15, 0.05]

emissions:
  source: >
    Representative engine-out values, NOT measured: Euro 4 petrol limits (CO 1.0,
    HC 0.10, NOx 0.08 g/km; PM: Euro 6 limit 0.0045 g/km as an upper bound) divided
    by the fuel mass per km of a car using 7.0 L/100 km (about the NEDC figure of a
    2.0 L compact car).
  limit_g_per_km: {co: 1.0, hc: 0.10, nox: 0.08, pm: 0.0045}
  reference_fuel_l_per_100km: 7.0
  temp_factor:
    source: Same representative cold-start multipliers as the Prius-like engine (docs/engine.md).
    temp_c: [20, 50, 90]
    fuel: [1.20, 1.08, 1.0]
    co: [5.0, 2.0, 1.0]
    hc: [5.0, 2.0, 1.0]
    nox: [2.0, 1.3, 1.0]
    pm: [2.0, 1.3, 1.0]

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
