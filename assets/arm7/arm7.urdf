<?xml version="1.0"?>
<!--
  arm7: a 7-joint serial arm of Lunar Leap's own design, for cross-checking the dynamics against
  Pinocchio with a fixed base (buildModelFromUrdf(path), no free flyer). Not a real product.

  What it exercises:
    - axes z, y, a non-axis-aligned (0, 0.6, 0.8), z (prismatic), x (continuous), -y, z;
    - joint origins with rpy, inertial origins with rpy and full (off-diagonal) inertia tensors;
    - one prismatic joint (joint4), one continuous joint (joint5);
    - damping / friction on some joints, zero on others;
    - a fixed tool link (merged into link7) and a massless fixed tcp frame (no <inertial>).
  Collision primitives are spheres, boxes and cylinders only (urdfdom, hence Pinocchio, has no
  <capsule>).
  All inertias are symmetric positive definite and satisfy the triangle inequality.
  Total mass 15.7 kg.
-->
<robot name="arm7">

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.1"/></geometry>
    </collision>
  </link>

  <!-- shoulder yaw -->
  <joint name="joint1" type="revolute">
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="80" velocity="2.0"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 -0.02 0.12" rpy="0.1 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.025" ixy="0.0005" ixz="-0.0003" iyy="0.024" iyz="0.001" izz="0.008"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.24"/></geometry>
    </collision>
  </link>

  <!-- shoulder pitch (joint frame yawed by 0.3 rad) -->
  <joint name="joint2" type="revolute">
    <origin xyz="0 0 0.25" rpy="0 0 0.3"/>
    <parent link="link1"/>
    <child link="link2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="80" velocity="2.0"/>
    <dynamics damping="0.5" friction="0.1"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.01 0 0.15" rpy="0 0.2 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.02" ixy="-0.0002" ixz="0.0008" iyy="0.021" iyz="0.0001" izz="0.004"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.3"/></geometry>
    </collision>
  </link>

  <!-- upper-arm twist about the skewed unit axis (0, 0.6, 0.8) -->
  <joint name="joint3" type="revolute">
    <origin xyz="0 0.02 0.3" rpy="0.2 -0.1 0"/>
    <parent link="link2"/>
    <child link="link3"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.9" upper="2.9" effort="40" velocity="2.5"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 0.01 0.1" rpy="0.3 0.1 -0.2"/>
      <mass value="2.0"/>
      <inertia ixx="0.012" ixy="0.0003" ixz="-0.0001" iyy="0.011" iyz="0.0002" izz="0.003"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.2"/></geometry>
    </collision>
  </link>

  <!-- telescopic forearm: prismatic along the joint z axis (joint frame pitched by 0.5 rad) -->
  <joint name="joint4" type="prismatic">
    <origin xyz="0.02 0 0.2" rpy="0 0.5 0"/>
    <parent link="link3"/>
    <child link="link4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="0.15" effort="200" velocity="0.5"/>
    <dynamics damping="2.0" friction="1.0"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.08" rpy="0 0 0.4"/>
      <mass value="1.5"/>
      <inertia ixx="0.008" ixy="0.0001" ixz="0" iyy="0.0075" iyz="-0.0002" izz="0.002"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.16"/></geometry>
    </collision>
  </link>

  <!-- wrist roll: continuous about x -->
  <joint name="joint5" type="continuous">
    <origin xyz="0 0 0.15" rpy="0 -0.5 0"/>
    <parent link="link4"/>
    <child link="link5"/>
    <axis xyz="1 0 0"/>
    <limit effort="20" velocity="3.0"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0.03 0 0.02" rpy="0.1 0.2 0.3"/>
      <mass value="1.2"/>
      <inertia ixx="0.002" ixy="0.0001" ixz="0.0002" iyy="0.004" iyz="0" izz="0.0035"/>
    </inertial>
    <collision>
      <origin xyz="0.03 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>

  <!-- wrist pitch about -y -->
  <joint name="joint6" type="revolute">
    <origin xyz="0.08 0 0.03" rpy="0.4 0 -0.3"/>
    <parent link="link5"/>
    <child link="link6"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.8" upper="1.8" effort="20" velocity="3.0"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0.04 0.005 0" rpy="0 0 0.25"/>
      <mass value="0.8"/>
      <inertia ixx="0.0008" ixy="-5e-05" ixz="2e-05" iyy="0.0015" iyz="3e-05" izz="0.0014"/>
    </inertial>
    <collision>
      <origin xyz="0.04 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.08"/></geometry>
    </collision>
  </link>

  <!-- flange rotation about z (joint frame pitched by pi/2) -->
  <joint name="joint7" type="revolute">
    <origin xyz="0.09 0 0" rpy="0 1.5707963267948966 0"/>
    <parent link="link6"/>
    <child link="link7"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="10" velocity="4.0"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0003" ixy="1e-05" ixz="0" iyy="0.0003" iyz="0" izz="0.0004"/>
    </inertial>
  </link>

  <!-- tool: welded to the flange, merged into link7's body -->
  <joint name="tool_joint" type="fixed">
    <origin xyz="0 0.01 0.06" rpy="0.3 0 0.5"/>
    <parent link="link7"/>
    <child link="tool"/>
  </joint>
  <link name="tool">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0.2 -0.3 0.1"/>
      <mass value="0.3"/>
      <inertia ixx="0.0002" ixy="1e-05" ixz="0" iyy="0.00025" iyz="0" izz="0.00012"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.09"/></geometry>
    </collision>
  </link>

  <!-- tool centre point: a massless frame (no <inertial>) -->
  <joint name="tcp_joint" type="fixed">
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <parent link="tool"/>
    <child link="tcp"/>
  </joint>
  <link name="tcp"/>

</robot>
