kind: ecvt
name: Prius-like one-mode input-split ECVT
source: >
  Toyota Prius (2010, third generation) numbers from Burress et al.,
  "Evaluation of the 2010 Toyota Prius Hybrid Synergy Drive System",
  ORNL/TM-2010/253, Oak Ridge National Laboratory, 2011: power-split device
  sun 30 teeth, ring 78 teeth; MG2 reduction planetary ratio 2.636 (MG2
  speed / ring speed); overall ring-to-wheel ratio (counter gears and final
  drive) 3.267 (the issue's "about 3.27"). Final-drive efficiency 1 here
  (lossless, the vehicle's driveline carries its losses). Wheel radius 0.30 m:
  rolling radius of a 195/65R15 tyre (free radius 0.317 m, about 5 %
  deflection), used only to turn vehicle speed into wheel speed in reports.
n_sun: 30
n_ring: 78
final_drive_ratio: 3.267
final_drive_efficiency: 1.0
mg2_ratio: 2.636
wheel_radius_m: 0.30
standstill_rad_s: 0.001
