# Planar 2R arm with unit links, the textbook example of differential kinematics
# (Siciliano et al., Robotics: Modelling, Planning and Control, 2009, Sec. 2.9.1 and 3.3).
name: planar_2r
joints:
  - {type: revolute, a: 1}
  - {type: revolute, a: 1}
