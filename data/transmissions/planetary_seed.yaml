kind: planetary
name: power-split planetary of the seed's Fig. 3.25 (Prius-like teeth)
source: >
  The seed gives no tooth counts; 30/78 are the sun/ring teeth of the Toyota
  Prius power-split device (Burress et al., "Evaluation of the 2010 Toyota
  Prius Hybrid Synergy Drive System", ORNL/TM-2010/253, 2011). Lossless
  (mesh efficiency 1) so the seed's Eqs. 3.52-3.64 are reproduced; member
  inertias neglected (lumped into the shafts' inertias).
n_sun: 30
n_ring: 78
mesh_efficiency: 1.0
j_sun_kgm2: 0
j_carrier_kgm2: 0
j_ring_kgm2: 0
v_still_mps: 0.1
