# Cylindrical RPP arm, classic DH.
# Source: Spong, Hutchinson & Vidyasagar, Robot Modeling and Control (2006), Ch. 3, the DH example
#   of the three-link cylindrical robot: rows (0, 0, d1, q1), (0, -90 deg, q2, 0),
#   (0, 0, q3, 0); T_0^3 = [c1 0 -s1 -s1 q3; s1 0 c1 c1 q3; 0 -1 0 d1 + q2].
# Numbers: the textbook leaves them symbolic; d1 = 0.5 m and strokes 0..0.8 m (lift) and
#   0..0.6 m (reach) are chosen here.
name: cylindrical_rpp
angle_unit: deg
joints:
  - {name: base,  type: revolute,  alpha: 0,   d: 0.5, limits: [-180, 180]}
  - {name: lift,  type: prismatic, alpha: -90, theta: 0, limits: [0, 0.8]}
  - {name: reach, type: prismatic, alpha: 0,   theta: 0, limits: [0, 0.6]}
