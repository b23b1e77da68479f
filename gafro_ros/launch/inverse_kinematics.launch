<launch>
  <!-- Inverse kinematics of any robot, with a target to drag in rviz:
       roslaunch gafro_ros inverse_kinematics.launch robot_description_file:=/path/robot.urdf [end_effector_joint:=J]
         [base_link:=L] [rviz:=true]
       The node streams the robot's state from the start (robot_state_publisher turns it into tf), serves
       solve_inverse_kinematics and reach_primitive, and offers an interactive marker (inverse_kinematics_node/target_marker)
       that the robot follows; its status is on inverse_kinematics_node/status. -->
  <arg name="robot_description_file" doc="the robot's URDF (a xacro file expanded first: xacro robot.urdf.xacro > robot.urdf)"/>
  <arg name="robot_semantic_file" default="" doc="its SRDF (MoveIt's semantic description), whose group states are named configurations; empty: none"/>
  <arg name="initial_configuration" default="" doc="the named configuration the robot starts in; empty: 'ready' where the SRDF has it"/>
  <arg name="end_effector_joint" default="" doc="the joint whose child frame is the end effector; empty: the robot's only leaf joint"/>
  <arg name="base_link" default="" doc="the link the chain starts from; empty: the robot's root link"/>
  <arg name="rviz" default="false" doc="start rviz with the robot, tf, the interactive target, the primitives and the status"/>
  <arg name="rviz_config" default="$(find gafro_ros)/config/inverse_kinematics.rviz" doc="rviz's configuration"/>
  <arg name="fixed_frame" default="$(arg base_link)" doc="rviz's fixed frame (default the base_link argument); empty: the configuration's, base_link"/>
  <arg name="restarts" default="50" doc="random restarts of the solver when a start does not converge"/>
  <arg name="use_soft_limits" default="true" doc="the safety_controller soft limits of the URDF as the joint limits"/>
  <arg name="publish_rate" default="50" doc="Hz of the robot state stream"/>
  <arg name="parameters" default="$(find gafro_ros)/config/no_parameters.yaml"
       doc="a YAML file of further private parameters of the node (e.g. initial_positions: {joint: position})"/>

  <param name="robot_description" textfile="$(arg robot_description_file)"/>
  <param if="$(eval robot_semantic_file != '')" name="robot_description_semantic" textfile="$(arg robot_semantic_file)"/>

  <!-- clear_params: no private parameter of an earlier run leaks into this one. -->
  <node pkg="gafro_ros" type="inverse_kinematics_node" name="inverse_kinematics_node" output="screen" clear_params="true">
    <param name="end_effector_joint" value="$(arg end_effector_joint)"/>
    <param name="base_link" value="$(arg base_link)"/>
    <param name="restarts" value="$(arg restarts)"/>
    <param name="use_soft_limits" value="$(arg use_soft_limits)"/>
    <param name="publish_rate" value="$(arg publish_rate)"/>
    <param name="initial_configuration" value="$(arg initial_configuration)"/>
    <rosparam command="load" file="$(arg parameters)"/>
  </node>

  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <remap from="joint_states" to="inverse_kinematics_node/joint_states"/>
  </node>

  <group if="$(arg rviz)">
    <node pkg="rviz" type="rviz" name="rviz"
          args="$(eval '-d ' + arg('rviz_config') + ((' -f ' + arg('fixed_frame')) if arg('fixed_frame') else ''))"/>
  </group>
</launch>
