kind: gearbox
name: 6-speed planetary automatic (ZF 6HP26 ratios)
source: >
  Ratios: ZF 6HP26 (ZF Friedrichshafen, 2001), 4.171 / 2.340 / 1.521 /
  1.143 / 0.867 / 0.691, reverse 3.403, as listed in the Wikipedia article
  "ZF 6HP transmission" (gear ratio table, 6HP26). Efficiencies per gear and
  the gearbox inertia are ASSUMED typical values (planetary AT gear-set
  efficiency 0.95-0.98 without the converter and pump losses), not ZF data.
ratios: [4.171, 2.340, 1.521, 1.143, 0.867, 0.691]
efficiencies: [0.96, 0.96, 0.97, 0.97, 0.97, 0.97]
reverse_ratio: 3.403
reverse_efficiency: 0.95
inertia_kgm2: 0.02
