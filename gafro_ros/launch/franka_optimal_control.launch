<launch>
  <!-- The Franka Emika Panda (franka_description's, with its hand) through optimal_control.launch:
       roslaunch gafro_ros franka_optimal_control.launch [rviz:=true]
       The simulated robot starts at rest in its ready pose; drag the marker in rviz and model predictive control brings
       the tool centre point onto the sphere about it. Service: optimal_control_node/plan_reaching_motion. -->
  <arg name="rviz" default="false" doc="start rviz with the robot, the interactive target, the target primitive, the tool paths and the last plan's poses"/>
  <arg name="use_soft_limits" default="true" doc="the safety_controller soft limits (where a real Franka's reflex stops it)"/>
  <arg name="mpc" default="true" doc="model predictive control of the simulated robot towards the target; false: it holds still"/>
  <include file="$(find gafro_ros)/launch/optimal_control.launch">
    <arg name="robot_description_file" value="$(find gafro)/robots/panda.urdf"/>
    <arg name="end_effector_joint" value="panda_hand_tcp_joint"/>
    <arg name="fixed_frame" value="panda_link0"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="use_soft_limits" value="$(arg use_soft_limits)"/>
    <arg name="mpc" value="$(arg mpc)"/>
    <!-- franka_ros's ready pose, a group state of the semantic description: the start. -->
    <arg name="robot_semantic_file" value="$(find gafro)/robots/panda.srdf"/>
  </include>
</launch>
