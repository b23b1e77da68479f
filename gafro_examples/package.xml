<?xml version="1.0"?>
<package format="3">
  <name>gafro_examples</name>
  <version>0.1.0</version>
  <description>Tutorial programs of gafro: multivectors, primitives, incidence, versors.</description>
  <maintainer email="maintainers@gafro.invalid">gafro maintainers</maintainer>
  <license>MPL-2.0</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>gafro</depend>

  <export>
    <build_type>catkin</build_type>
  </export>
</package>
