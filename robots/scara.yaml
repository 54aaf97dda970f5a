# Generic SCARA arm (textbook), classic DH, joints RRPR.
# Source: Spong, Hutchinson & Vidyasagar, Robot Modeling and Control (2006), Ch. 3, the DH example of
#   the SCARA manipulator: rows (a1, 0, 0, q1), (a2, 180 deg, 0, q2), (0, 0, q3, 0), (0, 0, d4, q4).
#   Tool position p = [a1 c1 + a2 c12, a1 s1 + a2 s12, -q3 - d4].
# Numbers: the textbook leaves them symbolic; a1 = 0.4, a2 = 0.3, d4 = 0.1 m and the stroke
#   0..0.2 m of joint 3 are chosen here (a typical small SCARA).
name: scara
angle_unit: deg
joints:
  - {name: shoulder, type: revolute,  a: 0.4, alpha: 0,   limits: [-130, 130]}
  - {name: elbow,    type: revolute,  a: 0.3, alpha: 180, limits: [-145, 145]}
  - {name: quill,    type: prismatic, a: 0,   alpha: 0,   limits: [0, 0.2]}
  - {name: roll,     type: revolute,  a: 0,   alpha: 0,   d: 0.1, limits: [-360, 360]}
