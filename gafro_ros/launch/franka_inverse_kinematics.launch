<launch>
  <!-- The Franka Emika Panda (franka_description's, with its hand) through inverse_kinematics.launch:
       roslaunch gafro_ros franka_inverse_kinematics.launch [rviz:=true]
       The robot starts in its ready pose; drag the marker in rviz and the arm follows. Services:
       solve_inverse_kinematics, reach_primitive. -->
  <arg name="rviz" default="false" doc="start rviz with the robot, the interactive target, the primitives and the status"/>
  <arg name="restarts" default="50" doc="random restarts of the solver when a start does not converge"/>
  <arg name="use_soft_limits" default="true" doc="the safety_controller soft limits (where a real Franka's reflex stops it)"/>
  <include file="$(find gafro_ros)/launch/inverse_kinematics.launch">
    <arg name="robot_description_file" value="$(find gafro)/robots/panda.urdf"/>
    <arg name="end_effector_joint" value="panda_hand_tcp_joint"/>
    <arg name="fixed_frame" value="panda_link0"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="restarts" value="$(arg restarts)"/>
    <arg name="use_soft_limits" value="$(arg use_soft_limits)"/>
    <!-- franka_ros's ready pose, a group state of the semantic description: the start. -->
    <arg name="robot_semantic_file" value="$(find gafro)/robots/panda.srdf"/>
  </include>
</launch>
