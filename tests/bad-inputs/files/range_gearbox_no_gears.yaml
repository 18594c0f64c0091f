kind: gearbox
name: corpus 4-speed
ratios: []
efficiencies: []
reverse_ratio: 3.4
reverse_efficiency: 0.95
inertia_kgm2: 0.02
