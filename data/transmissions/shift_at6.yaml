kind: shift
name: load-rate shift schedule for the 6-speed AT
source: >
  Calibration values of this project (the seed gives no numbers for L_up_f,
  L_dn_f, t_gsh): chosen so that up-shifts happen at light load and
  down-shifts under heavy load, with hysteresis L_up_f < L_dn_f and
  upshift_min_speed > downshift_speed (docs/transmission.md). Shift time
  0.5 s is typical of planetary ATs of the 2000s.
gearbox: transmissions/at6.yaml
upshift_load_fraction: 0.50
downshift_load_fraction: 0.90
shift_time_s: 0.5
min_time_in_gear_s: 2.0
upshift_min_speed_rpm: 1300
downshift_speed_rpm: 1000
max_input_speed_rpm: 6000
standstill_speed_rpm: 10
lockup_max_accel_rad_s2: 5
lockup_min_speed_rpm: 1100
