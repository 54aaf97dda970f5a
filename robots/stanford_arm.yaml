# Stanford arm (Scheinman), classic DH, joints RRPRRR.
# Source: P. Corke, Robotics Toolbox, mdl_stanford / models.DH.Stanford, kinematic data from
#   Paul, "Modelling, trajectory calculation and servoing of a computer controlled arm",
#   Stanford AIM-177 (1972), Fig. 2.3; same frame layout as Spong, Hutchinson & Vidyasagar,
#   Robot Modeling and Control (2006), Table 3.4 (Stanford manipulator), except for Corke's
#   theta3 = -90 deg and a3 = 0.0203 m on the prismatic row.
# Joint limits: Corke's qlim; joint 3 (the boom) travels 12 in to 50 in (0.3048..1.27 m).
# Assumptions: inches converted to metres (1 in = 0.0254 m). No tool offset (d6 = 0): the tool
#   frame is the wrist centre. Link masses/COMs of the toolbox are not carried over (several of
#   its COM offsets are not in metres).
name: stanford_arm
angle_unit: deg
joints:
  - {name: waist,    type: revolute,  a: 0,      alpha: -90, d: 0.412, limits: [-170, 170]}
  - {name: shoulder, type: revolute,  a: 0,      alpha: 90,  d: 0.154, limits: [-170, 170]}
  - {name: boom,     type: prismatic, a: 0.0203, alpha: 0,   theta: -90, limits: [12*0.0254, 50*0.0254]}
  - {name: wrist_1,  type: revolute,  a: 0,      alpha: -90, d: 0,     limits: [-170, 170]}
  - {name: wrist_2,  type: revolute,  a: 0,      alpha: 90,  d: 0,     limits: [-90, 90]}
  - {name: wrist_3,  type: revolute,  a: 0,      alpha: 0,   d: 0,     limits: [-170, 170]}
