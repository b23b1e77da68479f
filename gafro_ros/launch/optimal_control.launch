<launch>
  <!-- Optimal control of any robot of 7 joints, simulated, with a target to drag in rviz:
       roslaunch gafro_ros optimal_control.launch robot_description_file:=/path/robot.urdf [end_effector_joint:=J]
         [base_link:=L] [rviz:=true]
       The node simulates the robot driven by its joint torques and publishes joint_states (robot_state_publisher turns
       them into tf); it serves optimal_control_node/plan_reaching_motion, and with mpc:=true (the default) its model
       predictive control brings the end-effector frame's origin onto the target published on optimal_control_node/target
       or dragged in the interactive marker (optimal_control_node/target_marker). -->
  <arg name="robot_description_file" doc="the robot's URDF, with the inertias of its links (a xacro file expanded first: xacro robot.urdf.xacro > robot.urdf)"/>
  <arg name="robot_semantic_file" default="" doc="its SRDF (MoveIt's semantic description), whose group states are named configurations; empty: none"/>
  <arg name="initial_configuration" default="" doc="the named configuration the robot starts in; empty: 'ready' where the SRDF has it"/>
  <arg name="end_effector_joint" default="" doc="the joint whose child frame is the end effector; empty: the robot's only leaf joint"/>
  <arg name="base_link" default="" doc="the link the chain starts from; empty: the robot's root link"/>
  <arg name="rviz" default="false" doc="start rviz with the robot, the interactive target, the target primitive, the tool paths and the last plan's poses"/>
  <arg name="rviz_config" default="$(find gafro_ros)/config/optimal_control.rviz" doc="rviz's configuration"/>
  <arg name="fixed_frame" default="$(arg base_link)" doc="rviz's fixed frame (default the base_link argument); empty: the configuration's, base_link"/>
  <arg name="use_soft_limits" default="true" doc="the safety_controller soft limits of the URDF as the joint limits"/>
  <arg name="mpc" default="true" doc="model predictive control of the simulated robot towards the target; false: it holds still"/>
  <arg name="control_rate" default="100" doc="Hz of the simulation, of the controller's ticks and of joint_states"/>
  <arg name="parameters" default="$(find gafro_ros)/config/no_parameters.yaml"
       doc="a YAML file of further private parameters of the node (e.g. mpc_nodes, iterations_per_tick, target_radius)"/>

  <param name="robot_description" textfile="$(arg robot_description_file)"/>
  <param if="$(eval robot_semantic_file != '')" name="robot_description_semantic" textfile="$(arg robot_semantic_file)"/>

  <!-- clear_params: no private parameter of an earlier run leaks into this one. -->
  <node pkg="gafro_ros" type="optimal_control_node" name="optimal_control_node" output="screen" clear_params="true">
    <param name="end_effector_joint" value="$(arg end_effector_joint)"/>
    <param name="base_link" value="$(arg base_link)"/>
    <param name="use_soft_limits" value="$(arg use_soft_limits)"/>
    <param name="mpc" value="$(arg mpc)"/>
    <param name="control_rate" value="$(arg control_rate)"/>
    <param name="initial_configuration" value="$(arg initial_configuration)"/>
    <rosparam command="load" file="$(arg parameters)"/>
  </node>

  <!-- The node publishes joint_states as a robot's driver does: no remapping. -->
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>

  <group if="$(arg rviz)">
    <node pkg="rviz" type="rviz" name="rviz"
          args="$(eval '-d ' + arg('rviz_config') + ((' -f ' + arg('fixed_frame')) if arg('fixed_frame') else ''))"/>
  </group>
</launch>
