<?xml version="1.0" ?>
<robot name="jvrc1">
  <link name="base_link"/>
  <link name="R_HIP_P_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00196" ixy="0.0" ixz="0.0" iyy="0.00196" iyz="0.0" izz="0.00196"/>
    </inertial>
  </link>
  <link name="R_HIP_R_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00196" ixy="0.0" ixz="0.0" iyy="0.00196" iyz="0.0" izz="0.00196"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_HIP_R_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_HIP_R_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="R_HIP_Y_S">
    <inertial>
      <mass value="3.0"/>
      <origin rpy="0 -0 0" xyz="0.01 0.0 -0.22"/>
      <inertia ixx="0.031925" ixy="0.0" ixz="0.0" iyy="0.034525" iyz="0.0" izz="0.00865"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_HIP_Y_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_HIP_Y_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="R_KNEE_S">
    <inertial>
      <mass value="3.0"/>
      <origin rpy="0 -0 0" xyz="0.04 0.0 -0.16"/>
      <inertia ixx="0.031925" ixy="0.0" ixz="0.0" iyy="0.034525" iyz="0.0" izz="0.00865"/>
    </inertial>
    <visual>
      <origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.0" />
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_KNEE_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.0" />
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_KNEE_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="R_ANKLE_R_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00064" ixy="0.0" ixz="0.0" iyy="0.00064" iyz="0.0" izz="0.00064"/>
    </inertial>
  </link>
  <link name="R_ANKLE_P_S">
    <inertial>
      <mass value="1.5"/>
      <origin rpy="0 -0 0" xyz="0.03 0.0 -0.07"/>
      <inertia ixx="0.00141666666667" ixy="0.0" ixz="0.0" iyy="0.00561666666667" iyz="0.0" izz="0.00621666666667"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_ANKLE_P_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_ANKLE_P_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="L_HIP_P_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00196" ixy="0.0" ixz="0.0" iyy="0.00196" iyz="0.0" izz="0.00196"/>
    </inertial>
  </link>
  <link name="L_HIP_R_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00196" ixy="0.0" ixz="0.0" iyy="0.00196" iyz="0.0" izz="0.00196"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_HIP_R_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_HIP_R_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="L_HIP_Y_S">
    <inertial>
      <mass value="3.0"/>
      <origin rpy="0 -0 0" xyz="0.01 0.0 -0.22"/>
      <inertia ixx="0.031925" ixy="0.0" ixz="0.0" iyy="0.034525" iyz="0.0" izz="0.00865"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_HIP_Y_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_HIP_Y_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="L_KNEE_S">
    <inertial>
      <mass value="3.0"/>
      <origin rpy="0 -0 0" xyz="0.04 0.0 -0.16"/>
      <inertia ixx="0.031925" ixy="0.0" ixz="0.0" iyy="0.034525" iyz="0.0" izz="0.00865"/>
    </inertial>
    <visual>
      <origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_KNEE_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_KNEE_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="L_ANKLE_R_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00064" ixy="0.0" ixz="0.0" iyy="0.00064" iyz="0.0" izz="0.00064"/>
    </inertial>
  </link>
  <link name="L_ANKLE_P_S">
    <inertial>
      <mass value="1.5"/>
      <origin rpy="0 -0 0" xyz="0.03 0.0 -0.07"/>
      <inertia ixx="0.00141666666667" ixy="0.0" ixz="0.0" iyy="0.00561666666667" iyz="0.0" izz="0.00621666666667"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_ANKLE_P_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_ANKLE_P_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="WAIST_Y_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 -0.07"/>
      <inertia ixx="0.00173333333333" ixy="0.0" ixz="0.0" iyy="0.00173333333333" iyz="0.0" izz="0.0032"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/WAIST_Y_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/WAIST_Y_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="WAIST_P_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00245" ixy="0.0" ixz="0.0" iyy="0.002425" iyz="0.0" izz="0.002425"/>
    </inertial>
  </link>
  <link name="WAIST_R_S">
    <inertial>
      <mass value="10.0"/>
      <origin rpy="0 -0 0" xyz="0.02 0.0 0.24"/>
      <inertia ixx="0.157083333333" ixy="0.0" ixz="0.0" iyy="0.101083333333" iyz="0.0" izz="0.136666666667"/>
    </inertial>
    <visual>
      <origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/WAIST_R_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="0.0 0.0 0.0" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/WAIST_R_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="NECK_Y_S">
    <inertial>
      <mass value="0.5"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 -0.05"/>
      <inertia ixx="0.000729166666667" ixy="0.0" ixz="0.0" iyy="0.000729166666667" iyz="0.0" izz="0.000625"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/NECK_Y_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/NECK_Y_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="NECK_R_S">
    <inertial>
      <mass value="0.5"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.0005" ixy="0.0" ixz="0.0" iyy="0.0005" iyz="0.0" izz="0.0005"/>
    </inertial>
  </link>
  <link name="NECK_P_S">
    <inertial>
      <mass value="2.0"/>
      <origin rpy="0 -0 0" xyz="0.01 0.0 0.11"/>
      <inertia ixx="0.00968" ixy="0.0" ixz="0.0" iyy="0.00968" iyz="0.0" izz="0.00968"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 0.0 0.0" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/NECK_P_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 0.0 0.0" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/NECK_P_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="R_SHOULDER_P_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00196" ixy="0.0" ixz="0.0" iyy="0.00196" iyz="0.0" izz="0.00196"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_SHOULDER_P_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_SHOULDER_P_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="R_SHOULDER_R_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00196" ixy="0.0" ixz="0.0" iyy="0.00196" iyz="0.0" izz="0.00196"/>
    </inertial>
  </link>
  <link name="R_SHOULDER_Y_S">
    <inertial>
      <mass value="2.0"/>
      <origin rpy="0 -0 0" xyz="-0.01 0.0 -0.19"/>
      <inertia ixx="0.01365" ixy="0.0" ixz="0.0" iyy="0.0146" iyz="0.0" izz="0.00635"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_SHOULDER_Y_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_SHOULDER_Y_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="R_ELBOW_P_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="-0.02 0.0 -0.1"/>
      <inertia ixx="0.010675" ixy="0.0" ixz="0.0" iyy="0.010675" iyz="0.0" izz="0.0027"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_ELBOW_P_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_ELBOW_P_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="R_ELBOW_Y_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00064" ixy="0.0" ixz="0.0" iyy="0.00064" iyz="0.0" izz="0.00064"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_ELBOW_Y_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_ELBOW_Y_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="R_WRIST_R_S">
    <inertial>
      <mass value="0.5"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00032" ixy="0.0" ixz="0.0" iyy="0.00032" iyz="0.0" izz="0.00032"/>
    </inertial>
  </link>
  <link name="R_WRIST_Y_S">
    <inertial>
      <mass value="0.5"/>
      <origin rpy="0 -0 0" xyz="0.0 0.01 -0.06"/>
      <inertia ixx="0.0004625" ixy="0.0" ixz="0.0" iyy="0.0007625" iyz="0.0" izz="0.0004625"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_WRIST_Y_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_WRIST_Y_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="R_UTHUMB_S">
    <inertial>
      <mass value="0.2"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 -0.015"/>
      <inertia ixx="6.16666666667e-05" ixy="0.0" ixz="0.0" iyy="6.16666666667e-05" iyz="0.0" izz="2.66666666667e-05"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_UTHUMB_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_UTHUMB_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="R_LTHUMB_S">
    <inertial>
      <mass value="0.2"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 -0.015"/>
      <inertia ixx="6.16666666667e-05" ixy="0.0" ixz="0.0" iyy="6.16666666667e-05" iyz="0.0" izz="2.66666666667e-05"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_LTHUMB_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_LTHUMB_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="R_UINDEX_S">
    <inertial>
      <mass value="0.2"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 -0.015"/>
      <inertia ixx="6.16666666667e-05" ixy="0.0" ixz="0.0" iyy="6.16666666667e-05" iyz="0.0" izz="2.66666666667e-05"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_UINDEX_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_UINDEX_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="R_LINDEX_S">
    <inertial>
      <mass value="0.2"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 -0.015"/>
      <inertia ixx="6.16666666667e-05" ixy="0.0" ixz="0.0" iyy="6.16666666667e-05" iyz="0.0" izz="2.66666666667e-05"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_LINDEX_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_LINDEX_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="R_ULITTLE_S">
    <inertial>
      <mass value="0.2"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 -0.015"/>
      <inertia ixx="6.16666666667e-05" ixy="0.0" ixz="0.0" iyy="6.16666666667e-05" iyz="0.0" izz="2.66666666667e-05"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_ULITTLE_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_ULITTLE_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="R_LLITTLE_S">
    <inertial>
      <mass value="0.2"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 -0.015"/>
      <inertia ixx="6.16666666667e-05" ixy="0.0" ixz="0.0" iyy="6.16666666667e-05" iyz="0.0" izz="2.66666666667e-05"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_LLITTLE_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/R_LLITTLE_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="L_SHOULDER_P_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00196" ixy="0.0" ixz="0.0" iyy="0.00196" iyz="0.0" izz="0.00196"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_SHOULDER_P_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_SHOULDER_P_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="L_SHOULDER_R_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00196" ixy="0.0" ixz="0.0" iyy="0.00196" iyz="0.0" izz="0.00196"/>
    </inertial>
  </link>
  <link name="L_SHOULDER_Y_S">
    <inertial>
      <mass value="2.0"/>
      <origin rpy="0 -0 0" xyz="-0.01 0.0 -0.19"/>
      <inertia ixx="0.01365" ixy="0.0" ixz="0.0" iyy="0.0146" iyz="0.0" izz="0.00635"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_SHOULDER_Y_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_SHOULDER_Y_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="L_ELBOW_P_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="-0.02 0.0 -0.1"/>
      <inertia ixx="0.010675" ixy="0.0" ixz="0.0" iyy="0.010675" iyz="0.0" izz="0.0027"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_ELBOW_P_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_ELBOW_P_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="L_ELBOW_Y_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00064" ixy="0.0" ixz="0.0" iyy="0.00064" iyz="0.0" izz="0.00064"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_ELBOW_Y_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_ELBOW_Y_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="L_WRIST_R_S">
    <inertial>
      <mass value="0.5"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00032" ixy="0.0" ixz="0.0" iyy="0.00032" iyz="0.0" izz="0.00032"/>
    </inertial>
  </link>
  <link name="L_WRIST_Y_S">
    <inertial>
      <mass value="0.5"/>
      <origin rpy="0 -0 0" xyz="0.0 -0.01 -0.06"/>
      <inertia ixx="0.0004625" ixy="0.0" ixz="0.0" iyy="0.0007625" iyz="0.0" izz="0.0004625"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_WRIST_Y_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_WRIST_Y_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="L_UTHUMB_S">
    <inertial>
      <mass value="0.2"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 -0.015"/>
      <inertia ixx="6.16666666667e-05" ixy="0.0" ixz="0.0" iyy="6.16666666667e-05" iyz="0.0" izz="2.66666666667e-05"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_UTHUMB_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_UTHUMB_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="L_LTHUMB_S">
    <inertial>
      <mass value="0.2"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 -0.015"/>
      <inertia ixx="6.16666666667e-05" ixy="0.0" ixz="0.0" iyy="6.16666666667e-05" iyz="0.0" izz="2.66666666667e-05"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_LTHUMB_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_LTHUMB_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="L_UINDEX_S">
    <inertial>
      <mass value="0.2"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 -0.015"/>
      <inertia ixx="6.16666666667e-05" ixy="0.0" ixz="0.0" iyy="6.16666666667e-05" iyz="0.0" izz="2.66666666667e-05"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_UINDEX_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_UINDEX_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="L_LINDEX_S">
    <inertial>
      <mass value="0.2"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 -0.015"/>
      <inertia ixx="6.16666666667e-05" ixy="0.0" ixz="0.0" iyy="6.16666666667e-05" iyz="0.0" izz="2.66666666667e-05"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_LINDEX_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_LINDEX_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="L_ULITTLE_S">
    <inertial>
      <mass value="0.2"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 -0.015"/>
      <inertia ixx="6.16666666667e-05" ixy="0.0" ixz="0.0" iyy="6.16666666667e-05" iyz="0.0" izz="2.66666666667e-05"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_ULITTLE_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_ULITTLE_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="L_LLITTLE_S">
    <inertial>
      <mass value="0.2"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 -0.015"/>
      <inertia ixx="6.16666666667e-05" ixy="0.0" ixz="0.0" iyy="6.16666666667e-05" iyz="0.0" izz="2.66666666667e-05"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_LLITTLE_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/L_LLITTLE_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="PELVIS_S">
    <inertial>
      <mass value="10.0"/>
      <origin rpy="0 -0 0" xyz="-0.01 0.0 0.034"/>
      <inertia ixx="0.0895833333333" ixy="0.0" ixz="0.0" iyy="0.0895833333333" iyz="0.0" izz="0.1125"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/PELVIS_S.dae" />
      </geometry>
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/PELVIS_S.dae" />
      </geometry>
    </collision>
  </link>
  <joint name="waist" type="fixed">
    <parent link="base_link"/>
    <child link="PELVIS_S"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="R_HIP_P" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 -0.096 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <parent link="PELVIS_S"/>
    <child link="R_HIP_P_S"/>
    <limit effort="100.0" lower="-2.09439510239" upper="0.785398163397" velocity="12.56636"/>
  </joint>
  <joint name="R_HIP_R" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 2.77555756156e-17 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <parent link="R_HIP_P_S"/>
    <child link="R_HIP_R_S"/>
    <limit effort="100.0" lower="-0.785398163397" upper="0.349065850399" velocity="8.90117"/>
  </joint>
  <joint name="R_HIP_Y" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 2.77555756156e-17 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <parent link="R_HIP_R_S"/>
    <child link="R_HIP_Y_S"/>
    <limit effort="100.0" lower="-0.523598775598" upper="0.785398163397" velocity="8.90117"/>
  </joint>
  <joint name="R_KNEE" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="-0.02 2.77555756156e-17 -0.389"/>
    <axis xyz="0.0 1.0 0.0"/>
    <parent link="R_HIP_Y_S"/>
    <child link="R_KNEE_S"/>
    <limit effort="100.0" lower="0.0" upper="2.61799387799" velocity="14.66075"/>
  </joint>
  <joint name="R_ANKLE_R" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.04 1.11022302463e-16 -0.357"/>
    <axis xyz="1.0 0.0 0.0"/>
    <parent link="R_KNEE_S"/>
    <child link="R_ANKLE_R_S"/>
    <limit effort="100.0" lower="-0.610865238198" upper="0.785398163397" velocity="15.18435"/>
  </joint>
  <joint name="R_ANKLE_P" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="-1.73472347598e-17 -4.4408920985e-16 -1.11022302463e-16"/>
    <axis xyz="0.0 1.0 0.0"/>
    <parent link="R_ANKLE_R_S"/>
    <child link="R_ANKLE_P_S"/>
    <limit effort="100.0" lower="-1.4835298642" upper="0.959931088597" velocity="14.18435"/>
  </joint>
  <joint name="L_HIP_P" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.096 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <parent link="PELVIS_S"/>
    <child link="L_HIP_P_S"/>
    <limit effort="100.0" lower="-2.09439510239" upper="0.785398163397" velocity="12.56636"/>
  </joint>
  <joint name="L_HIP_R" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 -2.77555756156e-17 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <parent link="L_HIP_P_S"/>
    <child link="L_HIP_R_S"/>
    <limit effort="100.0" lower="-0.349065850399" upper="0.785398163397" velocity="8.90117"/>
  </joint>
  <joint name="L_HIP_Y" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 -2.77555756156e-17 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <parent link="L_HIP_R_S"/>
    <child link="L_HIP_Y_S"/>
    <limit effort="100.0" lower="-0.785398163397" upper="0.523598775598" velocity="8.90117"/>
  </joint>
  <joint name="L_KNEE" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="-0.02 -2.77555756156e-17 -0.389"/>
    <axis xyz="0.0 1.0 0.0"/>
    <parent link="L_HIP_Y_S"/>
    <child link="L_KNEE_S"/>
    <limit effort="100.0" lower="0.0" upper="2.61799387799" velocity="14.66075"/>
  </joint>
  <joint name="L_ANKLE_R" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.04 1.52655665886e-16 -0.357"/>
    <axis xyz="1.0 0.0 0.0"/>
    <parent link="L_KNEE_S"/>
    <child link="L_ANKLE_R_S"/>
    <limit effort="100.0" lower="-0.785398163397" upper="0.610865238198" velocity="15.18435"/>
  </joint>
  <joint name="L_ANKLE_P" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="-4.85722573274e-17 3.60822483003e-16 -2.22044604925e-16"/>
    <axis xyz="0.0 1.0 0.0"/>
    <parent link="L_ANKLE_R_S"/>
    <child link="L_ANKLE_P_S"/>
    <limit effort="100.0" lower="-1.4835298642" upper="0.959931088597" velocity="14.18435"/>
  </joint>
  <joint name="WAIST_Y" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 0.192"/>
    <axis xyz="0.0 0.0 1.0"/>
    <parent link="PELVIS_S"/>
    <child link="WAIST_Y_S"/>
    <limit effort="100.0" lower="-0.785398163397" upper="0.785398163397" velocity="8.90117"/>
  </joint>
  <joint name="WAIST_P" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 -1.11022302463e-16"/>
    <axis xyz="0.0 1.0 0.0"/>
    <parent link="WAIST_Y_S"/>
    <child link="WAIST_P_S"/>
    <limit effort="100.0" lower="-0.523598775598" upper="1.0471975512" velocity="8.90117"/>
  </joint>
  <joint name="WAIST_R" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 -1.11022302463e-16"/>
    <axis xyz="1.0 0.0 0.0"/>
    <parent link="WAIST_P_S"/>
    <child link="WAIST_R_S"/>
    <limit effort="100.0" lower="-0.872664625997" upper="0.872664625997" velocity="9.42477"/>
  </joint>
  <joint name="NECK_Y" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="-0.003 0.0 0.453"/>
    <axis xyz="0.0 0.0 1.0"/>
    <parent link="WAIST_R_S"/>
    <child link="NECK_Y_S"/>
    <limit effort="100.0" lower="-1.2217304764" upper="1.2217304764" velocity="5.23598"/>
  </joint>
  <joint name="NECK_R" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="8.23993651089e-18 0.0 2.22044604925e-16"/>
    <axis xyz="1.0 0.0 0.0"/>
    <parent link="NECK_Y_S"/>
    <child link="NECK_R_S"/>
    <limit effort="100.0" lower="-0.872664625997" upper="0.872664625997" velocity="5.75958"/>
  </joint>
  <joint name="NECK_P" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="8.23993651089e-18 0.0 2.22044604925e-16"/>
    <axis xyz="0.0 1.0 0.0"/>
    <parent link="NECK_R_S"/>
    <child link="NECK_P_S"/>
    <limit effort="100.0" lower="-0.872664625997" upper="1.0471975512" velocity="5.75958"/>
  </joint>
  <joint name="R_SHOULDER_P" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 -0.24 0.33"/>
    <axis xyz="0.0 1.0 0.0"/>
    <parent link="WAIST_R_S"/>
    <child link="R_SHOULDER_P_S"/>
    <limit effort="100.0" lower="-3.14159265359" upper="1.0471975512" velocity="8.90117"/>
  </joint>
  <joint name="R_SHOULDER_R" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 -2.77555756156e-17 -7.77156117238e-16"/>
    <axis xyz="1.0 0.0 0.0"/>
    <parent link="R_SHOULDER_P_S"/>
    <child link="R_SHOULDER_R_S"/>
    <limit effort="100.0" lower="-1.74532925199" upper="0.174532925199" velocity="8.90117"/>
  </joint>
  <joint name="R_SHOULDER_Y" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 -2.77555756156e-17 -7.77156117238e-16"/>
    <axis xyz="0.0 0.0 1.0"/>
    <parent link="R_SHOULDER_R_S"/>
    <child link="R_SHOULDER_Y_S"/>
    <limit effort="100.0" lower="-1.57079632679" upper="1.57079632679" velocity="4.18879"/>
  </joint>
  <joint name="R_ELBOW_P" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.004 2.77555756156e-17 -0.305"/>
    <axis xyz="0.0 1.0 0.0"/>
    <parent link="R_SHOULDER_Y_S"/>
    <child link="R_ELBOW_P_S"/>
    <limit effort="100.0" lower="-2.53072741539" upper="0.0" velocity="9.42477"/>
  </joint>
  <joint name="R_ELBOW_Y" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="-0.004 -4.99600361081e-16 -0.239"/>
    <axis xyz="0.0 0.0 1.0"/>
    <parent link="R_ELBOW_P_S"/>
    <child link="R_ELBOW_Y_S"/>
    <limit effort="100.0" lower="-1.91986217719" upper="1.91986217719" velocity="3.66519"/>
  </joint>
  <joint name="R_WRIST_R" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 2.77555756156e-16 -1.80411241502e-16"/>
    <axis xyz="1.0 0.0 0.0"/>
    <parent link="R_ELBOW_Y_S"/>
    <child link="R_WRIST_R_S"/>
    <limit effort="100.0" lower="-1.91986217719" upper="1.91986217719" velocity="5.75958"/>
  </joint>
  <joint name="R_WRIST_Y" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 2.77555756156e-16 -1.80411241502e-16"/>
    <axis xyz="0.0 0.0 1.0"/>
    <parent link="R_WRIST_R_S"/>
    <child link="R_WRIST_Y_S"/>
    <limit effort="100.0" lower="-2.61799387799" upper="2.61799387799" velocity="3.66519"/>
  </joint>
  <joint name="R_UTHUMB" type="fixed">
    <origin rpy="0.33 0 0" xyz="0.0 0.033 -0.084"/>
    <parent link="R_WRIST_Y_S"/>
    <child link="R_UTHUMB_S"/>
  </joint>
  <joint name="R_LTHUMB" type="fixed">
    <origin rpy="-0.33 0 0" xyz="0.0 -2.47024622979e-15 -0.045"/>
    <parent link="R_UTHUMB_S"/>
    <child link="R_LTHUMB_S"/>
    <mimic joint="R_UTHUMB" multiplier="3" offset="0"/>
  </joint>
  <joint name="R_UINDEX" type="fixed">
    <origin rpy="-0.33 0 0" xyz="0.025 -0.016 -0.084"/>
    <parent link="R_WRIST_Y_S"/>
    <child link="R_UINDEX_S"/>
    <mimic joint="R_UTHUMB" multiplier="-1" offset="0"/>
  </joint>
  <joint name="R_LINDEX" type="fixed">
    <origin rpy="0.33 0 0" xyz="3.46944695195e-17 -2.77555756156e-17 -0.045"/>
    <parent link="R_UINDEX_S"/>
    <child link="R_LINDEX_S"/>
    <mimic joint="R_UTHUMB" multiplier="-3" offset="0"/>
  </joint>
  <joint name="R_ULITTLE" type="fixed">
    <origin rpy="-0.33 0 0" xyz="-0.025 -0.016 -0.084"/>
    <parent link="R_WRIST_Y_S"/>
    <child link="R_ULITTLE_S"/>
    <mimic joint="R_UTHUMB" multiplier="-1" offset="0"/>
  </joint>
  <joint name="R_LLITTLE" type="fixed">
    <origin rpy="0.33 0 0" xyz="-3.46944695195e-17 -1.38777878078e-16 -0.045"/>
    <parent link="R_ULITTLE_S"/>
    <child link="R_LLITTLE_S"/>
    <mimic joint="R_UTHUMB" multiplier="-3" offset="0"/>
  </joint>
  <joint name="L_SHOULDER_P" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.24 0.33"/>
    <axis xyz="0.0 1.0 0.0"/>
    <parent link="WAIST_R_S"/>
    <child link="L_SHOULDER_P_S"/>
    <limit effort="100.0" lower="-3.14159265359" upper="1.0471975512" velocity="8.90117"/>
  </joint>
  <joint name="L_SHOULDER_R" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 2.77555756156e-17 -5.55111512313e-16"/>
    <axis xyz="1.0 0.0 0.0"/>
    <parent link="L_SHOULDER_P_S"/>
    <child link="L_SHOULDER_R_S"/>
    <limit effort="100.0" lower="-0.174532925199" upper="1.74532925199" velocity="8.90117"/>
  </joint>
  <joint name="L_SHOULDER_Y" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 2.77555756156e-17 -5.55111512313e-16"/>
    <axis xyz="0.0 0.0 1.0"/>
    <parent link="L_SHOULDER_R_S"/>
    <child link="L_SHOULDER_Y_S"/>
    <limit effort="100.0" lower="-1.57079632679" upper="1.57079632679" velocity="4.18879"/>
  </joint>
  <joint name="L_ELBOW_P" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.004 -2.77555756156e-17 -0.305"/>
    <axis xyz="0.0 1.0 0.0"/>
    <parent link="L_SHOULDER_Y_S"/>
    <child link="L_ELBOW_P_S"/>
    <limit effort="100.0" lower="-2.53072741539" upper="0.0" velocity="9.42477"/>
  </joint>
  <joint name="L_ELBOW_Y" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="-0.004 3.88578058619e-16 -0.239"/>
    <axis xyz="0.0 0.0 1.0"/>
    <parent link="L_ELBOW_P_S"/>
    <child link="L_ELBOW_Y_S"/>
    <limit effort="100.0" lower="-1.91986217719" upper="1.91986217719" velocity="3.66519"/>
  </joint>
  <joint name="L_WRIST_R" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 -2.77555756156e-16 -1.80411241502e-16"/>
    <axis xyz="1.0 0.0 0.0"/>
    <parent link="L_ELBOW_Y_S"/>
    <child link="L_WRIST_R_S"/>
    <limit effort="100.0" lower="-1.91986217719" upper="1.91986217719" velocity="5.75958"/>
  </joint>
  <joint name="L_WRIST_Y" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 -2.77555756156e-16 -1.80411241502e-16"/>
    <axis xyz="0.0 0.0 1.0"/>
    <parent link="L_WRIST_R_S"/>
    <child link="L_WRIST_Y_S"/>
    <limit effort="100.0" lower="-2.61799387799" upper="2.61799387799" velocity="3.66519"/>
  </joint>
  <joint name="L_UTHUMB" type="fixed">
    <origin rpy="-0.33 0 0" xyz="0.0 -0.033 -0.084"/>
    <parent link="L_WRIST_Y_S"/>
    <child link="L_UTHUMB_S"/>
  </joint>
  <joint name="L_LTHUMB" type="fixed">
    <origin rpy="0.33 0 0" xyz="0.0 2.16493489802e-15 -0.045"/>
    <parent link="L_UTHUMB_S"/>
    <child link="L_LTHUMB_S"/>
    <mimic joint="L_UTHUMB" multiplier="3" offset="0"/>
  </joint>
  <joint name="L_UINDEX" type="fixed">
    <origin rpy="0.33 0 0" xyz="0.025 0.016 -0.084"/>
    <parent link="L_WRIST_Y_S"/>
    <child link="L_UINDEX_S"/>
    <mimic joint="L_UTHUMB" multiplier="-1" offset="0"/>
  </joint>
  <joint name="L_LINDEX" type="fixed">
    <origin rpy="-0.33 0 0" xyz="3.46944695195e-17 1.38777878078e-16 -0.045"/>
    <parent link="L_UINDEX_S"/>
    <child link="L_LINDEX_S"/>
    <mimic joint="L_UTHUMB" multiplier="-3" offset="0"/>
  </joint>
  <joint name="L_ULITTLE" type="fixed">
    <origin rpy="0.33 0 0" xyz="-0.025 0.016 -0.084"/>
    <parent link="L_WRIST_Y_S"/>
    <child link="L_ULITTLE_S"/>
    <mimic joint="L_UTHUMB" multiplier="-1" offset="0"/>
  </joint>
  <joint name="L_LLITTLE" type="fixed">
    <origin rpy="-0.33 0 0" xyz="-3.46944695195e-17 2.77555756156e-17 -0.045"/>
    <parent link="L_ULITTLE_S"/>
    <child link="L_LLITTLE_S"/>
    <mimic joint="L_UTHUMB" multiplier="-3" offset="0"/>
  </joint>
  <link name="gsensor">
  </link>
  <joint name="gsensor_JOINT" type="fixed">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 0.0"/>
    <parent link="PELVIS_S"/>
    <child link="gsensor"/>
  </joint>
  <sensor name="gsensor_SENSOR" update_rate="20">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 0.0"/>
    <parent link="PELVIS_S"/>
  </sensor>
  <link name="gyrometer">
  </link>
  <joint name="gyrometer_JOINT" type="fixed">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 0.0"/>
    <parent link="PELVIS_S"/>
    <child link="gyrometer"/>
  </joint>
  <sensor name="gyrometer_SENSOR" update_rate="20">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 0.0"/>
    <parent link="PELVIS_S"/>
  </sensor>
  <link name="rfsensor">
  </link>
  <joint name="rfsensor_JOINT" type="fixed">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 0.0"/>
    <parent link="R_ANKLE_P_S"/>
    <child link="rfsensor"/>
  </joint>
  <sensor name="rfsensor_SENSOR" update_rate="20">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 0.0"/>
    <parent link="R_ANKLE_P_S"/>
  </sensor>
  <link name="lfsensor">
  </link>
  <joint name="lfsensor_JOINT" type="fixed">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 0.0"/>
    <parent link="L_ANKLE_P_S"/>
    <child link="lfsensor"/>
  </joint>
  <sensor name="lfsensor_SENSOR" update_rate="20">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 0.0"/>
    <parent link="L_ANKLE_P_S"/>
  </sensor>
  <link name="rcamera">
  </link>
  <joint name="rcamera_JOINT" type="fixed">
    <origin rpy="-2.09440867144 1.64830267294e-05 -1.57082487668" xyz="0.1 -0.03 0.09"/>
    <parent link="NECK_P_S"/>
    <child link="rcamera"/>
  </joint>
  <sensor name="rcamera_SENSOR" update_rate="30.0">
    <origin rpy="-2.09440867144 1.64830267294e-05 -1.57082487668" xyz="0.1 -0.03 0.09"/>
    <parent link="NECK_P_S"/>
    <camera>
      <image far="10.0" format="RGB8" height="480.0" hfov="1.0" near="0.0500000007451" width="640.0"/>
    </camera>
  </sensor>
  <link name="lcamera">
  </link>
  <joint name="lcamera_JOINT" type="fixed">
    <origin rpy="-2.09440867144 1.64830267294e-05 -1.57082487668" xyz="0.1 0.03 0.09"/>
    <parent link="NECK_P_S"/>
    <child link="lcamera"/>
  </joint>
  <sensor name="lcamera_SENSOR" update_rate="30.0">
    <origin rpy="-2.09440867144 1.64830267294e-05 -1.57082487668" xyz="0.1 0.03 0.09"/>
    <parent link="NECK_P_S"/>
    <camera>
      <image far="10.0" format="RGB8" height="480.0" hfov="1.0" near="0.0500000007451" width="640.0"/>
    </camera>
  </sensor>
  <link name="dcamera">
  </link>
  <joint name="dcamera_JOINT" type="fixed">
    <origin rpy="-2.09440867144 1.64830267294e-05 -1.57082487668" xyz="0.1 0.0 0.09"/>
    <parent link="NECK_P_S"/>
    <child link="dcamera"/>
  </joint>
  <sensor name="dcamera_SENSOR" update_rate="30.0">
    <origin rpy="-2.09440867144 1.64830267294e-05 -1.57082487668" xyz="0.1 0.0 0.09"/>
    <parent link="NECK_P_S"/>
    <camera>
      <image far="10.0" format="RGB8" height="480.0" hfov="1.0" near="0.0500000007451" width="640.0"/>
    </camera>
  </sensor>
  <link name="ranger">
  </link>
  <joint name="ranger_JOINT" type="fixed">
    <origin rpy="1.90331089466e-05 0.523612344569 -1.9033108947e-05" xyz="0.1 0.0 0.0"/>
    <parent link="NECK_P_S"/>
    <child link="ranger"/>
  </joint>
  <sensor name="ranger_SENSOR" update_rate="100.0">
    <origin rpy="1.90331089466e-05 0.523612344569 -1.9033108947e-05" xyz="0.1 0.0 0.0"/>
    <parent link="NECK_P_S"/>
    <ray>
      <horizontal max_angle="" min_angle="" resolution="1" samples="100"/>
      <vertical max_angle="0" min_angle="0" resolution="1" samples="1"/>
    </ray>
  </sensor>
  <link name="rhsensor">
  </link>
  <joint name="rhsensor_JOINT" type="fixed">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 0.0"/>
    <parent link="R_WRIST_Y_S"/>
    <child link="rhsensor"/>
  </joint>
  <sensor name="rhsensor_SENSOR" update_rate="20">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 0.0"/>
    <parent link="R_WRIST_Y_S"/>
  </sensor>
  <link name="lhsensor">
  </link>
  <joint name="lhsensor_JOINT" type="fixed">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 0.0"/>
    <parent link="L_WRIST_Y_S"/>
    <child link="lhsensor"/>
  </joint>
  <sensor name="lhsensor_SENSOR" update_rate="20">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 0.0"/>
    <parent link="L_WRIST_Y_S"/>
  </sensor>
  <!-- Virtual links -->
  <joint name="r_wrist_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <parent link="R_WRIST_Y_S"/>
    <child link="r_wrist"/>
  </joint>
  <link name="r_wrist"/>
  <joint name="l_wrist_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <parent link="L_WRIST_Y_S"/>
    <child link="l_wrist"/>
  </joint>
  <link name="l_wrist"/>
  <joint name="r_ankle_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <parent link="R_ANKLE_P_S"/>
    <child link="r_ankle"/>
  </joint>
  <link name="r_ankle"/>
  <joint name="l_ankle_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <parent link="L_ANKLE_P_S"/>
    <child link="l_ankle"/>
  </joint>
  <link name="l_ankle"/>
</robot>
