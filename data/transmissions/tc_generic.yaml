kind: torque_converter
name: generic passenger-car three-element converter
source: >
  Generic curve, not a measured unit. Shape of the classic three-element
  (pump, turbine, one-way stator) converter characteristic as published in
  Kotwicki, "Dynamic models for torque converter equipped vehicles", SAE
  820393 (1982), and Eriksson & Nielsen, "Modeling and Control of Engines and
  Drivelines", Wiley 2014, Sec. 14.8 / Fig. 14.9: torque ratio falling
  nearly linearly from its stall value to 1 at the coupling point, capacity
  (K-) factor nearly flat up to s_r ~ 0.6 and rising steeply towards s_r = 1;
  efficiency = s_r * torque ratio (peak at the coupling point), then s_r in
  the coupling range. Numbers chosen here: stall torque ratio 2.0, coupling
  point 0.87, K = 140 rpm/sqrt(N*m) at stall (stall speed 140*sqrt(190) =
  1930 rpm for a 190 N*m engine, inside the usual 1800-2400 rpm). The
  slip-rate limit, coasting speed and inertia are calibration values
  (assumed, typical orders of magnitude), documented in docs/transmission.md.
torque_ratio:
  speed_ratio: [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.87, 0.9, 0.95, 0.98, 1.0]
  ratio:       [2.0, 1.885, 1.770, 1.655, 1.540, 1.425, 1.310, 1.195, 1.080, 1.0, 1.0, 1.0, 1.0, 1.0]
k_factor:
  speed_ratio:     [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.87, 0.9, 0.95, 0.98, 1.0]
  rpm_per_sqrt_nm: [140, 140.5, 141, 142, 144, 147, 151, 158, 175, 200, 225, 310, 500, 1500]
slip_rate_limit_rad_s2: 150
coasting_speed_rpm: 650
inertia_kgm2: 0.05
locked_efficiency: 1.0
