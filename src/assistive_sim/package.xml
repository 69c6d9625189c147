<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>assistive_sim</name>
  <version>0.1.0</version>
  <description>Bullet simulation of the four Assistive Gym Jaco tasks with FCL success predicates.</description>
  <maintainer email="team@assistive-distill.dev">Assistive Distill team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>bullet</depend>
  <depend>libfcl-dev</depend>
  <depend>assimp</depend>
  <depend>urdfdom</depend>
  <depend>eigen</depend>
  <depend>jaco_model</depend>
  <depend>human_model</depend>

  <test_depend>gtest</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
