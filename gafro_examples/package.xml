<?xml version="1.0"?>
<package format="3">
  <name>gafro_examples</name>
  <version>0.1.0</version>
  <description>Tutorial programs of gafro: multivectors, primitives, incidence, versors, robots, inverse kinematics; and the ROS example visualizing_geometric_primitives (the Panda reaching primitives, shown in rviz).</description>
  <maintainer email="maintainers@gafro.invalid">gafro maintainers</maintainer>
  <license>MPL-2.0</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>gafro</depend>
  <!-- The ROS example: built when the workspace has these. -->
  <depend>gafro_msgs</depend>
  <depend>gafro_ros</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <exec_depend>gafro_rviz_plugins</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <test_depend>roslaunch</test_depend>

  <export>
    <build_type>catkin</build_type>
  </export>
</package>
