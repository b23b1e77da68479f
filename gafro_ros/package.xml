<?xml version="1.0"?>
<package format="3">
  <name>gafro_ros</name>
  <version>0.1.0</version>
  <description>gafro in ROS: conversions between gafro's primitives, motors, twists and wrenches and ROS messages, tf2 for the Stamped primitives, robots from URDF and robot_description, the urdf_to_yaml converter, an inverse-kinematics node, an optimal-control node (reaching motions planned by box-FDDP, a simulated robot under model predictive control) and a primitive publisher.</description>
  <maintainer email="maintainers@gafro.invalid">gafro maintainers</maintainer>
  <license>MPL-2.0</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>gafro</depend>
  <depend>gafro_msgs</depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>interactive_markers</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>urdfdom</depend>
  <depend>tinyxml2</depend>
  <depend>yaml-cpp</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>kdl_parser</test_depend>
  <!-- the optimal-control rostest's static transform (Debian has tf's static_transform_publisher, not tf2_ros') -->
  <test_depend>tf</test_depend>

  <export>
    <build_type>catkin</build_type>
  </export>
</package>
