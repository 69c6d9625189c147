<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>human_model</name>
  <version>0.1.0</version>
  <description>A parametric human body generated as URDF, with landmarks, bathing targets, poses and impairments.</description>
  <maintainer email="team@assistive-distill.dev">Assistive Distill team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>urdfdom</depend>
  <depend>eigen</depend>
  <build_depend>libcli11-dev</build_depend>

  <test_depend>gtest</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
