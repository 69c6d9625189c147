<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>distill_pipeline</name>
  <version>0.1.0</version>
  <description>The PPO -> successful trajectories -> diffusion policy -> evaluation pipeline.</description>
  <maintainer email="team@assistive-distill.dev">Assistive Distill team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>nn_core</depend>
  <depend>ppo</depend>
  <depend>ddpm_policy</depend>
  <depend>assistive_sim</depend>
  <depend>eval</depend>
  <depend>libhdf5-dev</depend>
  <depend>yaml-cpp</depend>
  <build_depend>nlohmann-json3-dev</build_depend>
  <build_depend>libcli11-dev</build_depend>

  <test_depend>gtest</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
