# KUKA KR 5 arc (6-axis arc-welding arm, 5 kg payload, 1411 mm reach), classic DH.
# Source: P. Corke, Robotics Toolbox, mdl_KR5 / models.DH.KR5 (DH table by G. Sinha, IIT Kanpur),
#   whose lengths are the KR 5 arc data-sheet dimensions: shoulder 400 mm above the base, 180 mm
#   shoulder offset, 600 mm upper arm, 120 mm elbow offset, 620 mm forearm, 115 mm flange.
#   The +-135 mm d2/d3 pair of that table cancels (alpha2 = 180 deg flips z).
# Joint limits: Corke's qlim (KUKA's axis ranges A1..A6). They are nominal here: KUKA's controller
#   counts A1..A6 with other signs and zeros than these DH angles.
# Tool: the 115 mm flange offset along z6, as Corke's KR5.tool = transl(0, 0, 0.115).
# At q = 0 the upper arm is horizontal along x0 and the forearm points down: the tool is at
#   [0.9, 0, -0.335] m with R = diag(1, -1, -1).
name: kuka_kr5
angle_unit: deg
joints:
  - {name: A1, type: revolute, a: 0.18, alpha: 90,  d: 0.4,   limits: [-155, 155]}
  - {name: A2, type: revolute, a: 0.6,  alpha: 180, d: 0.135, limits: [-180, 65]}
  - {name: A3, type: revolute, a: 0.12, alpha: -90, d: 0.135, limits: [-110, 170]}
  - {name: A4, type: revolute, a: 0,    alpha: 90,  d: 0.62,  limits: [-165, 165]}
  - {name: A5, type: revolute, a: 0,    alpha: -90, d: 0,     limits: [-140, 140]}
  - {name: A6, type: revolute, a: 0,    alpha: 0,   d: 0,     limits: [-180, 180]}
tool: {xyz: [0, 0, 0.115]}
