<?xml version="1.0"?>
<package format="3">
  <name>gafro_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services for gafro's geometric primitives: points, point pairs, lines, circles, planes, spheres, any multivector, scenes of them, inverse kinematics requests and optimal-control plans of reaching motions.</description>
  <maintainer email="maintainers@gafro.invalid">gafro maintainers</maintainer>
  <license>MPL-2.0</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>trajectory_msgs</depend>
  <exec_depend>message_runtime</exec_depend>

  <export>
    <build_type>catkin</build_type>
  </export>
</package>
