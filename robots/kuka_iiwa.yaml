# KUKA LBR iiwa 14 R820, 7 revolute joints, classic DH.
# Source: KUKA LBR iiwa 14 R820 DH parameters as commonly published (classic DH, frame {0} at the
#   robot base flange): a = 0 for every joint; d = [0.36, 0, 0.42, 0, 0.4, 0, 0.126] m;
#   alpha = [-90, 90, 90, -90, -90, 90, 0] deg; theta offsets 0.
# Joint limits: the LBR iiwa 14 R820 axis ranges: +-170 deg (A1, A3, A5), +-120 deg (A2, A4, A6),
#   +-175 deg (A7).
# Assumptions: no tool: the tool frame is {7} at the flange, 0.126 m past the wrist centre.
# At q = 0 the arm stands straight up: tool at [0, 0, 1.306] m.
name: kuka_iiwa
angle_unit: deg
joints:
  - {name: A1, type: revolute, alpha: -90, d: 0.36,  limits: [-170, 170]}
  - {name: A2, type: revolute, alpha: 90,  d: 0,     limits: [-120, 120]}
  - {name: A3, type: revolute, alpha: 90,  d: 0.42,  limits: [-170, 170]}
  - {name: A4, type: revolute, alpha: -90, d: 0,     limits: [-120, 120]}
  - {name: A5, type: revolute, alpha: -90, d: 0.4,   limits: [-170, 170]}
  - {name: A6, type: revolute, alpha: 90,  d: 0,     limits: [-120, 120]}
  - {name: A7, type: revolute, alpha: 0,   d: 0.126, limits: [-175, 175]}
