<?xml version="1.0"?>
<package format="3">
  <name>gafro_rviz_plugins</name>
  <version>0.1.0</version>
  <description>Rviz displays for gafro's geometric primitives: points, point pairs, lines, circles, planes, spheres, any multivector (recognised and drawn as the primitive it is) and mixed primitive messages; and a frame-rate display.</description>
  <maintainer email="maintainers@gafro.invalid">gafro maintainers</maintainer>
  <license>MPL-2.0</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>gafro</depend>
  <depend>gafro_msgs</depend>
  <depend>gafro_ros</depend>
  <depend>rviz</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <!-- The headless rviz test: an X server, Mesa's software GL, ImageMagick's import, numpy. -->
  <test_depend>xvfb</test_depend>
  <test_depend>libgl1-mesa-dri</test_depend>
  <test_depend>imagemagick</test_depend>
  <test_depend>python3-numpy</test_depend>

  <export>
    <build_type>catkin</build_type>
    <rviz plugin="${prefix}/plugin_description.xml"/>
  </export>
</package>
