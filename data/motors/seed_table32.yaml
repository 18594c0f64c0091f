kind: motor
name: seed Table 3.2 / Fig. 3.16 motor
source: >-
  Seed (Liu 2017, Section 3.2, Example 3.4): efficiency Table 3.2 verbatim
  (percent; rows rpm, columns N*m; motor + inverter + controller, used for
  both motoring and regenerating as the seed does). Envelope Fig. 3.16:
  about 220 N*m at low speed falling to about 80 N*m at 7000 rpm, read as
  constant torque 220 N*m up to the corner speed where 220*w = P_max, then
  constant power P_max = 80 N*m * 7000 rpm = 58.643 kW (corner 2546 rpm);
  the same envelope for regeneration (Eq. 3.35 uses one tau_max). Max speed
  7000 rpm (the end of Fig. 3.16). Spin loss 0 (Example 3.4 neglects it).
  Inertia 0.035 kg*m^2 is an assumption (the seed gives none): the order of
  a 60 kW permanent-magnet rotor (docs/motor.md).
inertia_kgm2: 0.035
max_speed_rpm: 7000
max_torque:
  peak_torque_nm: 220
  max_power_kw: 58.64306
efficiency:
  note: >-
    Table 3.2 of the seed, verbatim.
  speed_rpm: [1400, 2100, 2800, 3500, 4200, 4900, 5600, 6300]
  torque_nm: [34, 68, 103, 137, 162, 170, 205]
  efficiency_pct:
    - [94, 94, 92, 91, 89, 89, 89]
    - [95, 95, 94, 93, 92, 92, 91]
    - [94, 96, 95, 94, 94, 93, 93]
    - [94, 96, 96, 95, 94, 94, 94]
    - [94, 96, 96, 96, 95, 95, 94]
    - [93, 96, 97, 96, 96, 96, 95]
    - [93, 96, 96, 96, 96, 96, 96]
    - [93, 96, 96, 96, 96, 96, 96]
