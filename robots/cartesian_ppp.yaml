# Cartesian (gantry) PPP arm, classic DH.
# Source: the Cartesian manipulator of Spong, Hutchinson & Vidyasagar, Robot Modeling and Control
#   (2006), Ch. 1 and 3, with frames: rows (0, -90 deg, q1, 0), (0, -90 deg, q2, -90 deg), (0, 0, q3, 0).
#   These frames give z0 = vertical, z1 = y0, z2 = x0, so the tool is at p = [q3, q2, q1] with
#   x3 = z0, y3 = -y0, z3 = x0 (derived by hand from the DH product).
# Numbers: strokes 0..1 m on every axis are chosen here.
name: cartesian_ppp
angle_unit: deg
joints:
  - {name: z_axis, type: prismatic, alpha: -90, theta: 0,   limits: [0, 1]}
  - {name: y_axis, type: prismatic, alpha: -90, theta: -90, limits: [0, 1]}
  - {name: x_axis, type: prismatic, alpha: 0,   theta: 0,   limits: [0, 1]}
