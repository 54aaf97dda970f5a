# Rethink Robotics Sawyer, 7 revolute joints, classic DH.
# Source: D. Layeghi, "Dynamic and Kinematic Modelling of the Sawyer Arm" (2017), classic DH
#   table, as used by P. Corke, Robotics Toolbox, models.DH.Sawyer:
#   a1 = 81 mm; d = [317, 192.5, 400, 168.5, 400, 136.3, 133.75] mm; alpha = -90 deg on joints
#   1..6, 0 on joint 7; theta offsets 0.
# Conversion: mm -> m. The tool frame is {7} (the flange, 133.75 mm beyond joint 7's axis).
# No joint limits: the source table gives none, and the DH zero is not Rethink's URDF zero
#   (at q = 0 this table folds the arm: tool at [0.081, 0.1603, 0.18325] m).
name: rethink_sawyer
angle_unit: deg
joints:
  - {name: right_j0, type: revolute, a: 0.081, alpha: -90, d: 0.317}
  - {name: right_j1, type: revolute, a: 0,     alpha: -90, d: 0.1925}
  - {name: right_j2, type: revolute, a: 0,     alpha: -90, d: 0.400}
  - {name: right_j3, type: revolute, a: 0,     alpha: -90, d: 0.1685}
  - {name: right_j4, type: revolute, a: 0,     alpha: -90, d: 0.400}
  - {name: right_j5, type: revolute, a: 0,     alpha: -90, d: 0.1363}
  - {name: right_j6, type: revolute, a: 0,     alpha: 0,   d: 0.13375}
