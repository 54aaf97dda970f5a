# Planar 3R arm, classic DH (all twists 0, all joint axes parallel to z0).
# Source: Siciliano, Sciavicco, Villani & Oriolo, Robotics: Modelling, Planning and Control (2009),
#   Sec. 2.9.1 (three-link planar arm): p = [a1 c1 + a2 c12 + a3 c123,
#   a1 s1 + a2 s12 + a3 s123, 0], phi = q1 + q2 + q3.
# Numbers: the textbook leaves them symbolic; a = [1, 0.8, 0.5] (distinct, so that a swap shows).
name: planar_3r
joints:
  - {type: revolute, a: 1}
  - {type: revolute, a: 0.8}
  - {type: revolute, a: 0.5}
