# Unimation Puma 560, classic (standard) DH.
# Source: P. Corke, Robotics Toolbox, mdl_puma560 (MATLAB) / models.DH.Puma560 (Python), "params
#   of 8/95"; kinematics as in Corke & Armstrong-Helouvry, "A search for consensus among model
#   parameters reported for the PUMA 560 robot", ICRA 1994 (d3 = 150.05 mm); same frame layout as
#   Craig, Introduction to Robotics, Sec. 3.7.
# Joint limits: Corke's qlim (from Wang & Chen, IEEE T-RA 7(4), 1991), in degrees.
# Centres of mass: Armstrong, Khatib & Burdick, ICRA 1986, as converted to standard DH frames by
#   Corke (the toolbox's link field r, coordinates in frame {i}, metres).
# Assumptions: frame {0} is at the shoulder (as in mdl_puma560, d1 = 0); the shoulder axis is
#   0.672 m above the mounting surface (the Python model puts it into d1) - add
#   base: {xyz: [0, 0, 0.672]} to measure from the floor. No tool: the tool frame is {6}, the
#   wrist centre. At q = 0 ("qz") the tool is at [0.4521, -0.15005, 0.4318] m with R = I.
name: puma560
angle_unit: deg
joints:
  - {name: waist,     type: revolute, a: 0,      alpha: 90,  d: 0,       limits: [-160, 160], com: [0, 0, 0]}
  - {name: shoulder,  type: revolute, a: 0.4318, alpha: 0,   d: 0,       limits: [-45, 225],  com: [-0.3638, 0.006, 0.2275]}
  - {name: elbow,     type: revolute, a: 0.0203, alpha: -90, d: 0.15005, limits: [-225, 45],  com: [-0.0203, -0.0141, 0.070]}
  - {name: wrist_1,   type: revolute, a: 0,      alpha: 90,  d: 0.4318,  limits: [-110, 170], com: [0, 0.019, 0]}
  - {name: wrist_2,   type: revolute, a: 0,      alpha: -90, d: 0,       limits: [-100, 100], com: [0, 0, 0]}
  - {name: wrist_3,   type: revolute, a: 0,      alpha: 0,   d: 0,       limits: [-266, 266], com: [0, 0, 0.032]}
