<launch>
  <!-- The Franka Emika Panda reaching a point, a line, a plane, a sphere, a circle and a point pair, in rviz.
       target: all (each in turn, every `period` seconds) or one of point, line, plane, sphere, circle, point_pair.
       rviz: false runs the solver and the publishers only. -->
  <arg name="target" default="all"/>
  <arg name="period" default="4.0"/>
  <arg name="rviz" default="true"/>
  <arg name="rviz_config" default="$(find gafro_examples)/config/visualizing_geometric_primitives.rviz"/>

  <param name="robot_description" textfile="$(find gafro)/robots/panda.urdf"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
  <node pkg="gafro_examples" type="visualizing_geometric_primitives" name="visualizing_geometric_primitives" output="screen" required="true">
    <param name="target" value="$(arg target)"/>
    <param name="period" value="$(arg period)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)"/>
</launch>
