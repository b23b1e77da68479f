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
  <depend>tinyxml2</depend>
  <!-- the Python module gafro (built when pybind11 is found) -->
  <build_depend>pybind11-dev</build_depend>
  <build_depend>python3-dev</build_depend>
  <exec_depend>python3-numpy</exec_depend>
  <test_depend>gtest</test_depend>
  <test_depend>orocos_kdl</test_depend>
  <test_depend>kdl_parser</test_depend>
  <!-- the independent URDF reader the tests compare gafro's with -->
  <test_depend>urdfdom</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>catkin</build_type>
  </export>
</package>
