# KUKA LWR IV (LightWeight Robot 4), 7 revolute joints, classic DH.
# Source: A. De Luca, Robotics 1 lecture exercise "Denavit-Hartenberg frames for the KUKA LWR 4"
#   (Sapienza University of Rome, 09_Exercise_DH_KukaLWR4), also used by P. Corke, Robotics
#   Toolbox, models.DH.LWR4: alpha = [90, -90, -90, 90, 90, -90, 0] deg, d3 = 0.40, d5 = 0.39 m.
# Joint limits: KUKA LWR 4 axis ranges +-170 deg (joints 1, 3, 5, 7) and +-120 deg (joints 2, 4, 6).
# Assumptions: frame {0} is at the shoulder (De Luca's d1 = 0; add a base transform for the
#   height of the shoulder above the mounting flange). No tool: the tool frame is {7} at the
#   wrist centre (d7 = 0).
# At q = 0 the arm stands straight up: tool at [0, 0, 0.79] m.
name: kuka_lwr4
angle_unit: deg
joints:
  - {name: A1, type: revolute, alpha: 90,  d: 0,    limits: [-170, 170]}
  - {name: A2, type: revolute, alpha: -90, d: 0,    limits: [-120, 120]}
  - {name: E1, type: revolute, alpha: -90, d: 0.40, limits: [-170, 170]}
  - {name: A3, type: revolute, alpha: 90,  d: 0,    limits: [-120, 120]}
  - {name: A4, type: revolute, alpha: 90,  d: 0.39, limits: [-170, 170]}
  - {name: A5, type: revolute, alpha: -90, d: 0,    limits: [-120, 120]}
  - {name: A6, type: revolute, alpha: 0,   d: 0,    limits: [-170, 170]}
