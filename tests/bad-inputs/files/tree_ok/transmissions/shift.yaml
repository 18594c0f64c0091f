kind: shift
name: corpus shift schedule
gearbox: gb.yaml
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
