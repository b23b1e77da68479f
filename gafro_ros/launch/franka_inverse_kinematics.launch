<launch>
  <!-- The Franka Emika Panda's inverse kinematics as a service:
       roslaunch gafro_ros franka_inverse_kinematics.launch [rviz:=true]
       Services: solve_inverse_kinematics, reach_primitive. Each solution is published on
       inverse_kinematics_node/joint_states, which robot_state_publisher renders as tf. -->
  <arg name="rviz" default="false" doc="start rviz with the gafro_rviz_plugins configuration"/>
  <arg name="restarts" default="50" doc="random restarts of the solver when a start does not converge"/>

  <param name="robot_description" textfile="$(find gafro)/robots/panda.urdf"/>

  <node pkg="gafro_ros" type="inverse_kinematics_node" name="inverse_kinematics_node" output="screen">
    <param name="end_effector_joint" value="panda_hand_tcp_joint"/>
    <param name="restarts" value="$(arg restarts)"/>
  </node>

  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <remap from="joint_states" to="inverse_kinematics_node/joint_states"/>
  </node>

  <group if="$(arg rviz)">
    <node pkg="rviz" type="rviz" name="rviz" args="-d $(find gafro_ros)/config/franka_inverse_kinematics.rviz"/>
  </group>
</launch>
