<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>jaco_model</name>
  <version>0.1.0</version>
  <description>The Kinova Jaco 2 7-DoF (j2s7s300) as URDF with meshes, and its kinematics.</description>
  <maintainer email="team@assistive-distill.dev">Assistive Distill team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>urdfdom</depend>
  <depend>console_bridge</depend>
  <depend>assimp</depend>
  <depend>eigen</depend>

  <test_depend>gtest</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
