<?xml version="1.0"?>
<package format="3">
  <name>gafro</name>
  <version>0.1.0</version>
  <description>Geometric algebra for robotics: conformal geometric algebra with compile-time sparse multivectors, primitives and versors.</description>
  <maintainer email="maintainers@gafro.invalid">gafro maintainers</maintainer>
  <license>MPL-2.0</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>urdfdom</depend>
  <depend>tinyxml2</depend>
  <test_depend>gtest</test_depend>
  <test_depend>orocos_kdl</test_depend>
  <test_depend>kdl_parser</test_depend>

  <export>
    <build_type>catkin</build_type>
  </export>
</package>
