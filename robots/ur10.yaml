# Universal Robots UR10 (CB-series), classic DH, joints RRRRRR.
# Source: Universal Robots, "DH Parameters for calculations of kinematics and dynamics"
#   (universal-robots.com support article), UR10 table: d1 = 0.1273, a2 = -0.612, a3 = -0.5723,
#   d4 = 0.163941, d5 = 0.1157, d6 = 0.0922 (metres); alpha = [pi/2, 0, 0, pi/2, -pi/2, 0], theta offsets 0.
# Joint limits: +-360 deg on every joint (UR's controller range, +-2 pi).
# Notes: UR's negative a2, a3 put the zero configuration with the arm stretched horizontally along
#   -x0 (tool at [a2 + a3, -(d4 + d6), d1 - d5]). The tool frame is the tool flange ({6}).
name: ur10
joints:
  - {name: shoulder_pan,  type: revolute, a: 0,        alpha: pi/2,  d: 0.1273,   limits: [-2*pi, 2*pi]}
  - {name: shoulder_lift, type: revolute, a: -0.612,   alpha: 0,     d: 0,        limits: [-2*pi, 2*pi]}
  - {name: elbow,         type: revolute, a: -0.5723,  alpha: 0,     d: 0,        limits: [-2*pi, 2*pi]}
  - {name: wrist_1,       type: revolute, a: 0,        alpha: pi/2,  d: 0.163941, limits: [-2*pi, 2*pi]}
  - {name: wrist_2,       type: revolute, a: 0,        alpha: -pi/2, d: 0.1157,   limits: [-2*pi, 2*pi]}
  - {name: wrist_3,       type: revolute, a: 0,        alpha: 0,     d: 0.0922,   limits: [-2*pi, 2*pi]}
