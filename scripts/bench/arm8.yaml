# A synthetic 8-joint arm for the singularity-search benchmark: a KUKA iiwa 14 (robots/kuka_iiwa.yaml)
# on a rotary base offset 0.3 m from its own axis, classic DH.
name: arm8
angle_unit: deg
joints:
  - {name: B1, type: revolute, a: 0.3, alpha: 0,   d: 0.2,   limits: [-180, 180]}
  - {name: A1, type: revolute, alpha: -90, d: 0.36,  limits: [-170, 170]}
  - {name: A2, type: revolute, alpha: 90,  d: 0,     limits: [-120, 120]}
  - {name: A3, type: revolute, alpha: 90,  d: 0.42,  limits: [-170, 170]}
  - {name: A4, type: revolute, alpha: -90, d: 0,     limits: [-120, 120]}
  - {name: A5, type: revolute, alpha: -90, d: 0.4,   limits: [-170, 170]}
  - {name: A6, type: revolute, alpha: 90,  d: 0,     limits: [-120, 120]}
  - {name: A7, type: revolute, alpha: 0,   d: 0.126, limits: [-175, 175]}
