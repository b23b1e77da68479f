<launch>
  <!-- Publishes the primitives listed in a YAML file:
       roslaunch gafro_ros primitive_publisher.launch [primitives:=/path/to/list.yaml] -->
  <arg name="primitives" default="$(find gafro_ros)/config/primitives.yaml" doc="the list (see the README)"/>
  <node pkg="gafro_ros" type="primitive_publisher" name="primitive_publisher" output="screen">
    <rosparam command="load" file="$(arg primitives)"/>
  </node>
</launch>
