# Prius-like 1.8 L Atkinson-cycle gasoline engine (Toyota 2ZR-FXE class), for
# power-split baselines. Fuel map from a Willans-line model computed by the
# loader (fuel_model: willans); docs/engine.md gives every formula.
kind: engine
name: prius_2zr_fxe_1p8
source: >
  Ratings: Toyota's published 2ZR-FXE figures as used in the Prius: 73 kW at
  5200 rpm (3rd generation) and 142 N*m (3600 rpm as stated for the 4th
  generation; the 3rd generation quotes 4000 rpm), 1798 cm^3, peak brake
  thermal efficiency ~40 % (Toyota, 4th-generation Prius announcement). Friction
  mep: Heywood, Internal Combustion Engine Fundamentals (1988), Eq. 13.15, the
  motored total-friction correlation for 845 cm^3 - 2.0 L SI engines,
  tfmep[bar] = 0.97 + 0.15 (N/1000) + 0.05 (N/1000)^2 (no reduction taken for
  this low-friction engine: a conservative choice). Other values: documented
  choices in docs/engine.md.
fuel: gasoline               # GREET preset: 0.7447 kg/L, 43.45 MJ/kg, 86.3 % C
displacement_l: 1.798
inertia_kg_m2: 0.15          # documented choice: 4-cylinder crank + light flywheel/damper
idle_speed_rpm: 1000         # the Prius holds ~1000 rpm when the engine idles (warm-up)
firing_speed_rpm: 400        # documented choice: MG1 spins the engine well past this
stall_speed_rpm: 300
max_speed_rpm: 5500          # documented choice: a little above the 5200 rpm rated speed

accessories:
  # None driven by the engine: "The 1.8-liter Prius engine is the first Toyota
  # power plant that requires no belts under the hood" (Toyota's 2010 Prius press
  # release, as quoted at https://www.carstuffshow.com/blogs/a-beltless-engine.htm):
  # water pump, A/C compressor and steering are electric. Every accessory is an
  # electrical load on the bus, the vehicle file's accessory_power_w (FASTSim's
  # aux_kw 1.05 kW, which covers all accessories). Before, 500 W here (the seed's
  # Fig. 3.6(a) shape) counted them a second time.
  speed_rpm: [0]
  power_w: [0]

max_torque:
  source: >
    142 N*m at 3600 rpm and 73 kW at 5200 rpm (134.1 N*m) from the rating; the
    rest is the flat shape typical of a naturally aspirated Atkinson engine
    (~110 N*m at 1000 rpm, i.e. bmep 7.7 bar) falling to 125 N*m at 5500 rpm.
  speed_rpm: [1000, 2000, 3000, 3600, 4400, 5200, 5500]
  torque_nm: [110, 126, 138, 142, 140, 134.1, 125]

fuel_model: willans
willans:
  # fuel power = (P_brake + P_friction(w)) / eta_i, P_friction = fmep Vd w / (4 pi);
  # eta_i is calibrated by the loader so the best brake efficiency on the
  # max-torque curve equals 0.40 (it comes out 0.461).
  peak_brake_efficiency: 0.40
  fmep_bar: [0.97, 0.15, 0.05]
# closed_throttle omitted: derived from the same fmep (Eq. 3.2 form), docs/engine.md.

emissions:
  source: >
    Representative engine-out values, NOT measured: Euro 4 petrol limits (Directive
    98/69/EC stage B: CO 1.0, HC 0.10, NOx 0.08 g/km; PM not regulated for petrol,
    the Euro 6 limit 0.0045 g/km taken as an upper bound) divided by the fuel mass
    per km of a car using 3.9 L/100 km (about the Prius NEDC figure).
  limit_g_per_km: {co: 1.0, hc: 0.10, nox: 0.08, pm: 0.0045}
  reference_fuel_l_per_100km: 3.9
  temp_factor:
    source: >
      Representative cold-start multipliers (documented choice, docs/engine.md):
      fuel +20 % at 20 degC; CO and HC x5 and NOx x2 before the three-way
      catalyst lights off; PM x2; all 1 at the thermostat temperature.
    temp_c: [20, 50, 90]
    fuel: [1.20, 1.08, 1.0]
    co: [5.0, 2.0, 1.0]
    hc: [5.0, 2.0, 1.0]
    nox: [2.0, 1.3, 1.0]
    pm: [2.0, 1.3, 1.0]

thermal:
  capacity_kj_per_k: 50      # ~5 kg coolant * 3.6 + ~70 kg metal * 0.46 kJ/kgK
  coolant_fraction: 0.30     # SI engines reject a larger share to the coolant (Heywood Ch. 12)
  ua_w_per_k: 10
  thermostat_c: 90

governor:                    # same discrete PID as the seed's Example 3.2
  kp: 4
  ki: 0.01
  kd: 0.001
  sample_time_s: 0.01
  feedforward: true
