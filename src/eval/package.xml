<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>eval</name>
  <version>0.1.0</version>
  <description>Paired evaluation of policies on fixed seeds, statistics, risk metrics and reports.</description>
  <maintainer email="team@assistive-distill.dev">Assistive Distill team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>assistive_sim</depend>
  <build_depend>nlohmann-json3-dev</build_depend>
  <build_depend>libcli11-dev</build_depend>
  <depend>libosmesa6-dev</depend>
  <depend>libpng-dev</depend>

  <test_depend>gtest</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
