<?xml version="1.0"?>
<!-- Kinova Jaco 2, 7 DoF, spherical wrist, 3 fingers (j2s7s300), written for this workspace from the
     published kinematic and inertial numbers (shared/reference/assistive_gym.md section 4).
     Joint origins, axes, limits and masses are Kinova's; the meshes are our own parametric shapes
     (apps/jaco_model_generate_meshes.cpp) and the inertias are those of solid cylinders of each
     link's size and mass. Units: metres, radians, kilograms. -->
<robot name="j2s7s300">
  <material name="carbon"><color rgba="0.15 0.15 0.15 1"/></material>
  <link name="root">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/>
    </inertial>
  </link>
  <joint name="j2s7s300_joint_base" type="fixed">
    <parent link="root"/>
    <child link="j2s7s300_link_base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="j2s7s300_link_base">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_base.obj" scale="1 1 1"/></geometry>
      <material name="carbon"/>
    </visual>
    <!-- no collision geometry, as in Assistive Gym's j2s7s300_gym.urdf -->
    <inertial>
      <origin xyz="0 0 0.078375" rpy="0 0 0"/>
      <mass value="0.46784"/>
      <inertia ixx="1.1642e-03" ixy="0" ixz="0" iyy="1.1642e-03" iyz="0" izz="4.1263e-04"/>
    </inertial>
  </link>
  <joint name="j2s7s300_joint_1" type="continuous">
    <parent link="j2s7s300_link_base"/>
    <child link="j2s7s300_link_1"/>
    <origin xyz="0 0 0.15675" rpy="0 3.14159265359 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28319" upper="6.28319" effort="2000" velocity="1"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="j2s7s300_link_1">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_1.obj" scale="1 1 1"/></geometry>
      <material name="carbon"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_1.obj" scale="1 1 1"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 -0.059375" rpy="0 0 0"/>
      <mass value="0.7477"/>
      <inertia ixx="1.2084e-03" ixy="0" ixz="0" iyy="1.2084e-03" iyz="0" izz="6.5947e-04"/>
    </inertial>
  </link>
  <joint name="j2s7s300_joint_2" type="revolute">
    <parent link="j2s7s300_link_1"/>
    <child link="j2s7s300_link_2"/>
    <origin xyz="0 0.0016 -0.11875" rpy="-1.57079632679 0 3.14159265359"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.820305" upper="5.462881" effort="2000" velocity="1"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="j2s7s300_link_2">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_2.obj" scale="1 1 1"/></geometry>
      <material name="carbon"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_2.obj" scale="1 1 1"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 -0.1025 0" rpy="0 0 0"/>
      <mass value="0.8447"/>
      <inertia ixx="3.2961e-03" ixy="0" ixz="0" iyy="6.7576e-04" iyz="0" izz="3.2961e-03"/>
    </inertial>
  </link>
  <joint name="j2s7s300_joint_3" type="continuous">
    <parent link="j2s7s300_link_2"/>
    <child link="j2s7s300_link_3"/>
    <origin xyz="0 -0.205 0" rpy="-1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28319" upper="6.28319" effort="2000" velocity="1"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="j2s7s300_link_3">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_3.obj" scale="1 1 1"/></geometry>
      <material name="carbon"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_3.obj" scale="1 1 1"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 -0.1025" rpy="0 0 0"/>
      <mass value="0.8447"/>
      <inertia ixx="3.2961e-03" ixy="0" ixz="0" iyy="3.2961e-03" iyz="0" izz="6.7576e-04"/>
    </inertial>
  </link>
  <joint name="j2s7s300_joint_4" type="revolute">
    <parent link="j2s7s300_link_3"/>
    <child link="j2s7s300_link_4"/>
    <origin xyz="0 0 -0.205" rpy="1.57079632679 0 3.14159265359"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.523599" upper="5.759587" effort="2000" velocity="1"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="j2s7s300_link_4">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_4.obj" scale="1 1 1"/></geometry>
      <material name="carbon"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_4.obj" scale="1 1 1"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0.10365 -0.0057" rpy="0 0 0"/>
      <mass value="0.6763"/>
      <inertia ixx="2.6360e-03" ixy="0" ixz="0" iyy="4.1423e-04" iyz="0" izz="2.6360e-03"/>
    </inertial>
  </link>
  <joint name="j2s7s300_joint_5" type="continuous">
    <parent link="j2s7s300_link_4"/>
    <child link="j2s7s300_link_5"/>
    <origin xyz="0 0.2073 -0.0114" rpy="-1.57079632679 0 3.14159265359"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28319" upper="6.28319" effort="2000" velocity="1"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="j2s7s300_link_5">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_5.obj" scale="1 1 1"/></geometry>
      <material name="carbon"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_5.obj" scale="1 1 1"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 -0.051875" rpy="0 0 0"/>
      <mass value="0.463"/>
      <inertia ixx="5.3384e-04" ixy="0" ixz="0" iyy="5.3384e-04" iyz="0" izz="2.3706e-04"/>
    </inertial>
  </link>
  <joint name="j2s7s300_joint_6" type="revolute">
    <parent link="j2s7s300_link_5"/>
    <child link="j2s7s300_link_6"/>
    <origin xyz="0 0 -0.10375" rpy="1.57079632679 0 3.14159265359"/>
    <axis xyz="0 0 1"/>
    <limit lower="1.134464" upper="5.148721" effort="2000" velocity="1"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="j2s7s300_link_6">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_6.obj" scale="1 1 1"/></geometry>
      <material name="carbon"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_6.obj" scale="1 1 1"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0.051875 0" rpy="0 0 0"/>
      <mass value="0.463"/>
      <inertia ixx="5.3384e-04" ixy="0" ixz="0" iyy="2.3706e-04" iyz="0" izz="5.3384e-04"/>
    </inertial>
  </link>
  <joint name="j2s7s300_joint_7" type="continuous">
    <parent link="j2s7s300_link_6"/>
    <child link="j2s7s300_link_7"/>
    <origin xyz="0 0.10375 0" rpy="-1.57079632679 0 3.14159265359"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28319" upper="6.28319" effort="2000" velocity="1"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="j2s7s300_link_7">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_7.obj" scale="1 1 1"/></geometry>
      <material name="carbon"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_7.obj" scale="1 1 1"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 -0.0575" rpy="0 0 0"/>
      <mass value="0.99"/>
      <inertia ixx="1.5923e-03" ixy="0" ixz="0" iyy="1.5923e-03" iyz="0" izz="1.0024e-03"/>
    </inertial>
  </link>
  <joint name="j2s7s300_joint_end_effector" type="fixed">
    <parent link="j2s7s300_link_7"/>
    <child link="j2s7s300_end_effector"/>
    <origin xyz="0 0 -0.16" rpy="3.14159265359 0 0"/>
  </joint>
  <link name="j2s7s300_end_effector">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
    </inertial>
  </link>
  <joint name="j2s7s300_joint_finger_1" type="revolute">
    <parent link="j2s7s300_link_7"/>
    <child link="j2s7s300_link_finger_1"/>
    <origin xyz="0.00279 0.03126 -0.11467" rpy="-1.57079632679 0.6493 1.3596"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2" effort="2000" velocity="1"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="j2s7s300_link_finger_1">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_finger_1.obj" scale="1 1 1"/></geometry>
      <material name="carbon"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_finger_1.obj" scale="1 1 1"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.022 -0.0015 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="5.0000e-07" ixy="0" ixz="0" iyy="1.8633e-06" iyz="0" izz="1.8633e-06"/>
    </inertial>
  </link>
  <joint name="j2s7s300_joint_finger_tip_1" type="fixed">
    <parent link="j2s7s300_link_finger_1"/>
    <child link="j2s7s300_link_finger_tip_1"/>
    <origin xyz="0.044 -0.003 0" rpy="0 0 0"/>
  </joint>
  <link name="j2s7s300_link_finger_tip_1">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_finger_tip_1.obj" scale="1 1 1"/></geometry>
      <material name="carbon"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_finger_tip_1.obj" scale="1 1 1"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="3.2000e-07" ixy="0" ixz="0" iyy="1.4933e-06" iyz="0" izz="1.4933e-06"/>
    </inertial>
  </link>
  <joint name="j2s7s300_joint_finger_2" type="revolute">
    <parent link="j2s7s300_link_7"/>
    <child link="j2s7s300_link_finger_2"/>
    <origin xyz="0.02226 -0.02707 -0.11482" rpy="-1.57079632679 0.6493 -1.3861"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2" effort="2000" velocity="1"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="j2s7s300_link_finger_2">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_finger_2.obj" scale="1 1 1"/></geometry>
      <material name="carbon"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_finger_2.obj" scale="1 1 1"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.022 -0.0015 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="5.0000e-07" ixy="0" ixz="0" iyy="1.8633e-06" iyz="0" izz="1.8633e-06"/>
    </inertial>
  </link>
  <joint name="j2s7s300_joint_finger_tip_2" type="fixed">
    <parent link="j2s7s300_link_finger_2"/>
    <child link="j2s7s300_link_finger_tip_2"/>
    <origin xyz="0.044 -0.003 0" rpy="0 0 0"/>
  </joint>
  <link name="j2s7s300_link_finger_tip_2">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_finger_tip_2.obj" scale="1 1 1"/></geometry>
      <material name="carbon"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_finger_tip_2.obj" scale="1 1 1"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="3.2000e-07" ixy="0" ixz="0" iyy="1.4933e-06" iyz="0" izz="1.4933e-06"/>
    </inertial>
  </link>
  <joint name="j2s7s300_joint_finger_3" type="revolute">
    <parent link="j2s7s300_link_7"/>
    <child link="j2s7s300_link_finger_3"/>
    <origin xyz="-0.02226 -0.02707 -0.11482" rpy="-1.57079632679 0.6493 -1.7555"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2" effort="2000" velocity="1"/>
    <dynamics damping="0" friction="0"/>
  </joint>
  <link name="j2s7s300_link_finger_3">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_finger_3.obj" scale="1 1 1"/></geometry>
      <material name="carbon"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_finger_3.obj" scale="1 1 1"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.022 -0.0015 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="5.0000e-07" ixy="0" ixz="0" iyy="1.8633e-06" iyz="0" izz="1.8633e-06"/>
    </inertial>
  </link>
  <joint name="j2s7s300_joint_finger_tip_3" type="fixed">
    <parent link="j2s7s300_link_finger_3"/>
    <child link="j2s7s300_link_finger_tip_3"/>
    <origin xyz="0.044 -0.003 0" rpy="0 0 0"/>
  </joint>
  <link name="j2s7s300_link_finger_tip_3">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_finger_tip_3.obj" scale="1 1 1"/></geometry>
      <material name="carbon"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/j2s7s300_link_finger_tip_3.obj" scale="1 1 1"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="3.2000e-07" ixy="0" ixz="0" iyy="1.4933e-06" iyz="0" izz="1.4933e-06"/>
    </inertial>
  </link>
</robot>
