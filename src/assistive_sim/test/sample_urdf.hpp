#pragma once
// Small URDF strings for tests: no files, every feature the loader handles.
#include <string>

namespace assistive_sim::test {

/// base -> (revolute z, limits +-1) link1 -> (continuous y) link2 -> (fixed) tip; offset and
/// rotated inertial frames, box, cylinder and sphere collisions.
inline std::string three_link_arm_urdf() {
  return R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base">
    <inertial><origin xyz="0 0 0.05"/><mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="link1">
    <inertial><origin xyz="0.1 0 0" rpy="0.3 0 0.2"/><mass value="1.0"/>
      <inertia ixx="0.002" ixy="0.0005" ixz="0" iyy="0.01" iyz="0" izz="0.011"/></inertial>
    <collision><origin xyz="0.1 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.02" length="0.2"/></geometry></collision>
  </link>
  <link name="link2">
    <inertial><origin xyz="0 0 0.08"/><mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0002"/></inertial>
    <collision><origin xyz="0 0 0.08"/><geometry><box size="0.03 0.03 0.16"/></geometry></collision>
  </link>
  <link name="tip">
    <collision><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base"/><child link="link1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.5"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <joint name="joint2" type="continuous">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0.2 0 0" rpy="0.4 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="link2"/><child link="tip"/>
    <origin xyz="0 0 0.16"/>
  </joint>
</robot>)";
}

}  // namespace assistive_sim::test
