# Anthropomorphic arm with spherical wrist (6 revolute joints), classic DH.
# Source: Siciliano et al., Robotics: Modelling, Planning and Control (2009), Sec. 2.9.7:
#   rows (0, pi/2, 0, q1), (a2, 0, 0, q2), (0, pi/2, 0, q3), (0, -pi/2, d4, q4), (0, pi/2, 0, q5),
#   (0, 0, d6, q6); the wrist centre is p_w = [c1 (a2 c2 + d4 s23), s1 (a2 c2 + d4 s23),
#   a2 s2 - d4 c23] and the tool p = p_w + d6 a, a the approach vector.
# Numbers: the textbook leaves them symbolic; a2 = 0.5, d4 = 0.4, d6 = 0.1 m are chosen here.
name: anthropomorphic_spherical_wrist
joints:
  - {type: revolute, a: 0,   alpha: pi/2,  d: 0}
  - {type: revolute, a: 0.5, alpha: 0,     d: 0}
  - {type: revolute, a: 0,   alpha: pi/2,  d: 0}
  - {type: revolute, a: 0,   alpha: -pi/2, d: 0.4}
  - {type: revolute, a: 0,   alpha: pi/2,  d: 0}
  - {type: revolute, a: 0,   alpha: 0,     d: 0.1}
