# Anthropomorphic arm (3 revolute joints, no shoulder offset), classic DH.
# Source: Siciliano et al., Robotics: Modelling, Planning and Control (2009), Sec. 2.9.4 (anthropomorphic arm):
#   rows (0, pi/2, 0, q1), (a2, 0, 0, q2), (a3, 0, 0, q3); direct kinematics (2.66):
#   p = [c1 (a2 c2 + a3 c23), s1 (a2 c2 + a3 c23), a2 s2 + a3 s23].
# Numbers: the textbook leaves them symbolic; a2 = 0.5, a3 = 0.4 m are chosen here.
name: anthropomorphic_3r
joints:
  - {name: waist,    type: revolute, a: 0,   alpha: pi/2}
  - {name: shoulder, type: revolute, a: 0.5, alpha: 0}
  - {name: elbow,    type: revolute, a: 0.4, alpha: 0}
