# Conventional baseline: a 2.0 L gasoline car through a 6-speed automatic.
kind: vehicle
name: conventional
architecture: conventional
source: >-
  Baseline for comparison with seed-series: the same mid-size body (test mass
  1450 kg = seed-series' 1500 kg less its motor, generator and pack, a
  documented estimate; Cd 0.30, A 2.2 m^2, Crr 0.009, wheel radius 0.30 m,
  wheel inertia 4 x 0.8 kg*m^2 from FASTSim's 0.815 per wheel in
  ../shared/reference-vehicles) with a 2.0 L port-injected gasoline engine
  (data/engines/si_2p0_conventional.yaml: Willans-line map, 35 % peak brake
  efficiency) and the 6-speed automatic's ratios
  (data/transmissions/at6.yaml, ZF 6HP26) shifted by the quasi-static
  schedule of pt_conventional.c with the shift_at6 thresholds. Final drive
  3.2 (documented choice: 6th gear at 120 km/h turns the engine at about
  2350 rpm), efficiency 0.97. Accessories 300 W through an alternator of
  efficiency 0.6 (documented assumption: claw-pole alternators run at about
  50-65 %). No stop-start: the engine idles at stops (750 rpm), declutched; braking is
  all friction (docs/vehicles.md). The 6-speed AT launches through the
  generic three-element torque converter of
  data/transmissions/tc_generic.yaml (Eqs. 3.65-3.73), locked on the shift
  controller's command (Eq. 3.84). Why not the
  seed's diesel: Table 3.1 implies brake efficiencies of 50-58 % (see
  docs/vehicles.md), which would make a conventional car look like a hybrid
  (3.75 L/100 km on UDDS); a baseline must be a realistic car.
body:
  mass_kg: 1450
  cd: 0.30
  frontal_area_m2: 2.2
  crr: 0.009
  air_density_kg_per_m3: 1.2
driveline:
  ratio: 3.2
  efficiency: 0.97
  wheel_radius_m: 0.30
  wheel_inertia_kgm2: 3.2
brakes:
  max_torque_nm: 6000
engine: ../engines/si_2p0_conventional.yaml
gearbox: ../transmissions/at6.yaml
torque_converter: ../transmissions/tc_generic.yaml
shift: ../transmissions/shift_at6.yaml
accessory_power_w: 300
alternator_efficiency: 0.6
ambient_temp_c: 25
ems:
  strategy: engine
