<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>ppo</name>
  <version>0.1.0</version>
  <description>Proximal Policy Optimization on nn_core with its own small Env interface.</description>
  <maintainer email="team@assistive-distill.dev">Assistive Distill team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>nn_core</depend>
  <depend>yaml-cpp</depend>
  <build_depend>cli11</build_depend>

  <test_depend>gtest</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
