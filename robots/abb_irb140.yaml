# ABB IRB 140 (6 kg, 810 mm reach), classic DH.
# Source: ABB IRB 140 data sheet / product specification dimensions: shoulder 352 mm above the
#   base, 70 mm shoulder offset, 360 mm upper arm, 380 mm forearm, 65 mm from the wrist centre to
#   the flange (calibration pose: wrist centre 712 mm high, flange 515 mm forward). DH frame layout
#   as in P. Corke, Robotics Toolbox, mdl_irb140 / models.DH.IRB140 (after ARTE's IRB140 model).
# Conversion: mm -> m. Joint 2 has a -90 deg theta offset (not in Corke's table) so that q = 0 is
#   ABB's calibration pose (upper arm vertical, forearm horizontal along x0), and q2, q3 then
#   count like ABB's axes 2 and 3 (positive tilts forward / lowers the forearm).
# Joint limits: ABB's working ranges, axis 1 +-180, axis 2 -90..+110, axis 3 -230..+50,
#   axis 4 +-200, axis 5 +-120, axis 6 +-400 deg. The signs of axes 4-6 follow these DH frames
#   and were not checked against ABB's controller.
name: abb_irb140
angle_unit: deg
joints:
  - {name: axis_1, type: revolute, a: 0.070, alpha: -90, d: 0.352, limits: [-180, 180]}
  - {name: axis_2, type: revolute, a: 0.360, alpha: 0,   d: 0, theta: -90, limits: [-90, 110]}
  - {name: axis_3, type: revolute, a: 0,     alpha: -90, d: 0,     limits: [-230, 50]}
  - {name: axis_4, type: revolute, a: 0,     alpha: 90,  d: 0.380, limits: [-200, 200]}
  - {name: axis_5, type: revolute, a: 0,     alpha: -90, d: 0,     limits: [-120, 120]}
  - {name: axis_6, type: revolute, a: 0,     alpha: 0,   d: 0.065, limits: [-400, 400]}
