# Kinova Jaco (6-DOF, 60-degree "curved" wrist), classic DH.
# Source: Kinova, "DH Parameters of Jaco", version 1.0.8 (July 25, 2013), classic DH table, as
#   transcribed in P. Corke, Robotics Toolbox, mdl_jaco / models.DH.Jaco:
#   D1 = 0.2755, D2 = 0.4100, D3 = 0.2073, D4 = D5 = 0.0743, D6 = 0.1687, e2 = 0.0098 m,
#   wrist half-angle aa = 30 deg, d4b = D3 + sin(aa)/sin(2aa) D4, d5b = sin(aa)/sin(2aa) (D4 + D5),
#   d6b = sin(aa)/sin(2aa) D5 + D6, with sin(aa)/sin(2aa) = 1/sqrt(3) for aa = 30 deg.
#   (Kinova's later Jaco v2 6DOF document gives D4 = D5 = 0.0741 and D6 = 0.1600.)
# Theta offsets from the table's "DH algo" column: -90, +90, 0, -180, +100 deg on joints 2..6.
# Assumption: Kinova's table has theta1 = -q1 (joint 1 turns about -z0); the robot-file schema has
#   no sign flip, so q1 here is minus Kinova's actuator angle 1. Kinematic structure unchanged.
# No joint limits: the document gives none (joints 1, 4, 5, 6 turn continuously).
name: kinova_jaco
angle_unit: deg
joints:
  - {type: revolute, a: 0,      alpha: 90,  d: 0.2755}
  - {type: revolute, a: 0.4100, alpha: 180, d: 0,                      theta: -90}
  - {type: revolute, a: 0,      alpha: 90,  d: -0.0098,                theta: 90}
  - {type: revolute, a: 0,      alpha: 60,  d: -(0.2073 + 0.0743/sqrt(3))}
  - {type: revolute, a: 0,      alpha: 60,  d: -(0.0743 + 0.0743)/sqrt(3), theta: -180}
  - {type: revolute, a: 0,      alpha: 180, d: -(0.0743/sqrt(3) + 0.1687), theta: 100}
