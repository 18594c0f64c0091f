kind: vehicle
name: corpus conventional
architecture: conventional
body:
  mass_kg: 1450
  cd: 0.30
  frontal_area_m2: 2.2
  crr: 0.009
driveline:
  ratio: 3.2
  efficiency: 0.97
  wheel_radius_m: 0.30
brakes:
  max_torque_nm: 6000
engine: @DATA@/engines
gearbox: @DATA@/transmissions/at6.yaml
shift: @DATA@/transmissions/shift_at6.yaml
accessory_power_w: 300
alternator_efficiency: 0.6
ems:
  strategy: engine
