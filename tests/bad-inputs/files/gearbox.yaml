kind: gearbox
name: corpus 4-speed
ratios: [3.5, 2.0, 1.3, 0.9]
efficiencies: [0.96, 0.96, 0.97, 0.97]
reverse_ratio: 3.4
reverse_efficiency: 0.95
inertia_kgm2: 0.02
