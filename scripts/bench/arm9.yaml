# A synthetic 9-joint arm for the singularity-search benchmark: scripts/bench/arm8.yaml on a
# linear track (a prismatic joint along the base x axis, 0..1.5 m), classic DH.
name: arm9
angle_unit: deg
joints:
  - {name: T1, type: prismatic, a: 0, alpha: -90, theta: 90, limits: [0, 1.5]}
  - {name: B1, type: revolute, a: 0.3, alpha: 90, d: 0.2,   limits: [-180, 180]}
  - {name: A1, type: revolute, alpha: -90, d: 0.36,  limits: [-170, 170]}
  - {name: A2, type: revolute, alpha: 90,  d: 0,     limits: [-120, 120]}
  - {name: A3, type: revolute, alpha: 90,  d: 0.42,  limits: [-170, 170]}
  - {name: A4, type: revolute, alpha: -90, d: 0,     limits: [-120, 120]}
  - {name: A5, type: revolute, alpha: -90, d: 0.4,   limits: [-170, 170]}
  - {name: A6, type: revolute, alpha: 90,  d: 0,     limits: [-120, 120]}
  - {name: A7, type: revolute, alpha: 0,   d: 0.126, limits: [-175, 175]}
