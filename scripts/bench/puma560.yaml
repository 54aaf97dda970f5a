# The benchmarks' 6-joint arm: Puma 560, classic DH (Corke, Robotics, Vision and Control, 2nd ed.),
# metres, with a tool offset d6 = 0.0563 so that the tool origin is off the wrist centre. The same
# table as kPuma in bench_kinematics.cpp.
name: puma560-bench
joints:
  - {type: revolute, a: 0,      alpha: pi/2,  d: 0}
  - {type: revolute, a: 0.4318, alpha: 0,     d: 0}
  - {type: revolute, a: 0.0203, alpha: -pi/2, d: 0.15005}
  - {type: revolute, a: 0,      alpha: pi/2,  d: 0.4318}
  - {type: revolute, a: 0,      alpha: -pi/2, d: 0}
  - {type: revolute, a: 0,      alpha: 0,     d: 0.0563}
