# The Panda's ready pose (the "ready" state of franka_ros's panda_moveit_config): the IK node starts there.
initial_positions:
  panda_joint1: 0.0
  panda_joint2: -0.785398
  panda_joint3: 0.0
  panda_joint4: -2.356194
  panda_joint5: 0.0
  panda_joint6: 1.570796
  panda_joint7: 0.785398
