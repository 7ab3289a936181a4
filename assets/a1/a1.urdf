<?xml version="1.0"?>
<!--
  Unitree A1 quadruped for Lunar Leap: collision primitives only, no visuals or meshes.

  Physical data follow the A1 description shipped with pybullet_data (a1/a1.urdf):
    trunk 4.713 kg, hip 0.696 kg, thigh 1.013 kg, calf 0.166 kg, foot 0.06 kg, and two 0.001 kg
    dummy links per leg/trunk (imu_link, <leg>_upper_shoulder) with I = 1e-4 kg m^2;
    total 12.458 kg. Limits: hip +-0.802851455917 rad, 20 N m, 52.4 rad/s;
    thigh [-1.0471975512, 4.18879020479] rad, 55 N m, 28.6 rad/s;
    calf [-2.69653369433, -0.916297857297] rad, 55 N m, 28.6 rad/s. Damping 0, friction 0.
  (The newer Unitree-published description differs: see README.md.)

  Frames (URDF convention: x forward, y left, z up; the child link frame is the joint frame).
  Leg order FR, FL, RR, RL (F/R = front/rear: x = +-0.183; R/L = right/left: y sign -/+).
  Per leg: trunk -<L>_hip_joint (x)-> <L>_hip -<L>_upper_joint (y)-> <L>_upper (thigh, 0.2 m)
           -<L>_lower_joint (y)-> <L>_lower (calf, 0.2 m) -<L>_toe_fixed-> <L>_toe (foot centre).
  <L>_upper_shoulder (fixed on the hip, 0.081 m outboard) carries only a collision cylinder.
  The inertia tensors of the hips and thighs are mirrored between left and right legs
  (signs of the y com offset and of ixy, iyz); right thighs have their com at +y.
-->
<robot name="a1">

  <!-- ============================== trunk ============================== -->
  <link name="trunk">
    <inertial>
      <origin xyz="0.012731 0.002186 0.000515" rpy="0 0 0"/>
      <mass value="4.713"/>
      <inertia ixx="0.01683993" ixy="8.3902e-05" ixz="0.000597679"
               iyy="0.056579028" iyz="2.5134e-05" izz="0.064713601"/>
    </inertial>
    <!-- body box 0.267 x 0.194 x 0.114 m, centred on the trunk frame -->
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.267 0.194 0.114"/></geometry>
    </collision>
  </link>

  <!-- IMU: a 0.001 kg dummy at the trunk origin (kept: it is part of the published mass) -->
  <joint name="imu_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="imu_link"/>
  </joint>
  <link name="imu_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>

  <!-- ============================== FR: front right ============================== -->
  <joint name="FR_hip_joint" type="revolute">
    <origin xyz="0.183 -0.047 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="FR_hip"/>
    <axis xyz="1 0 0"/>
    <dynamics damping="0" friction="0"/>
    <limit lower="-0.802851455917" upper="0.802851455917" effort="20" velocity="52.4"/>
  </joint>
  <link name="FR_hip">
    <inertial>
      <origin xyz="-0.003311 -0.000635 3.1e-05" rpy="0 0 0"/>
      <mass value="0.696"/>
      <inertia ixx="0.000469246" ixy="9.409e-06" ixz="-3.42e-07"
               iyy="0.00080749" iyz="4.66e-07" izz="0.000552929"/>
    </inertial>
    <!-- hip motor: cylinder r 0.046, l 0.04, axis along y (rolled by pi/2) -->
    <collision>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.046" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="FR_hip_fixed" type="fixed">
    <origin xyz="0 -0.081 0" rpy="0 0 0"/>
    <parent link="FR_hip"/>
    <child link="FR_upper_shoulder"/>
  </joint>
  <link name="FR_upper_shoulder">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <!-- thigh motor: cylinder r 0.041, l 0.032, axis along y -->
    <collision>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.041" length="0.032"/></geometry>
    </collision>
  </link>
  <joint name="FR_upper_joint" type="revolute">
    <origin xyz="0 -0.08505 0" rpy="0 0 0"/>
    <parent link="FR_hip"/>
    <child link="FR_upper"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0" friction="0"/>
    <limit lower="-1.0471975512" upper="4.18879020479" effort="55" velocity="28.6"/>
  </joint>
  <link name="FR_upper">
    <inertial>
      <origin xyz="-0.003237 0.022327 -0.027326" rpy="0 0 0"/>
      <mass value="1.013"/>
      <inertia ixx="0.005529065" ixy="-4.825e-06" ixz="0.000343869"
               iyy="0.005139339" iyz="-2.2448e-05" izz="0.001367788"/>
    </inertial>
    <!-- thigh: box 0.2 x 0.0245 x 0.034 m, long axis pitched onto -z, centred 0.1 m down -->
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 1.57079632679 0"/>
      <geometry><box size="0.2 0.0245 0.034"/></geometry>
    </collision>
  </link>
  <joint name="FR_lower_joint" type="revolute">
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <parent link="FR_upper"/>
    <child link="FR_lower"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0" friction="0"/>
    <limit lower="-2.69653369433" upper="-0.916297857297" effort="55" velocity="28.6"/>
  </joint>
  <link name="FR_lower">
    <inertial>
      <origin xyz="0.006435 0 -0.107388" rpy="0 0 0"/>
      <mass value="0.166"/>
      <inertia ixx="0.002997972" ixy="0" ixz="-0.000141163"
               iyy="0.003014022" iyz="0" izz="3.2426e-05"/>
    </inertial>
    <!-- calf: box 0.2 x 0.016 x 0.016 m, centred 0.1 m down -->
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 1.57079632679 0"/>
      <geometry><box size="0.2 0.016 0.016"/></geometry>
    </collision>
  </link>
  <joint name="FR_toe_fixed" type="fixed">
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <parent link="FR_lower"/>
    <child link="FR_toe"/>
  </joint>
  <link name="FR_toe">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <!-- foot: sphere r 0.02 centred on the toe frame -->
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>

  <!-- ============================== FL: front left ============================== -->
  <joint name="FL_hip_joint" type="revolute">
    <origin xyz="0.183 0.047 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="FL_hip"/>
    <axis xyz="1 0 0"/>
    <dynamics damping="0" friction="0"/>
    <limit lower="-0.802851455917" upper="0.802851455917" effort="20" velocity="52.4"/>
  </joint>
  <link name="FL_hip">
    <inertial>
      <origin xyz="-0.003311 0.000635 3.1e-05" rpy="0 0 0"/>
      <mass value="0.696"/>
      <inertia ixx="0.000469246" ixy="-9.409e-06" ixz="-3.42e-07"
               iyy="0.00080749" iyz="-4.66e-07" izz="0.000552929"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.046" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="FL_hip_fixed" type="fixed">
    <origin xyz="0 0.081 0" rpy="0 0 0"/>
    <parent link="FL_hip"/>
    <child link="FL_upper_shoulder"/>
  </joint>
  <link name="FL_upper_shoulder">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.041" length="0.032"/></geometry>
    </collision>
  </link>
  <joint name="FL_upper_joint" type="revolute">
    <origin xyz="0 0.08505 0" rpy="0 0 0"/>
    <parent link="FL_hip"/>
    <child link="FL_upper"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0" friction="0"/>
    <limit lower="-1.0471975512" upper="4.18879020479" effort="55" velocity="28.6"/>
  </joint>
  <link name="FL_upper">
    <inertial>
      <origin xyz="-0.003237 -0.022327 -0.027326" rpy="0 0 0"/>
      <mass value="1.013"/>
      <inertia ixx="0.005529065" ixy="4.825e-06" ixz="0.000343869"
               iyy="0.005139339" iyz="2.2448e-05" izz="0.001367788"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 1.57079632679 0"/>
      <geometry><box size="0.2 0.0245 0.034"/></geometry>
    </collision>
  </link>
  <joint name="FL_lower_joint" type="revolute">
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <parent link="FL_upper"/>
    <child link="FL_lower"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0" friction="0"/>
    <limit lower="-2.69653369433" upper="-0.916297857297" effort="55" velocity="28.6"/>
  </joint>
  <link name="FL_lower">
    <inertial>
      <origin xyz="0.006435 0 -0.107388" rpy="0 0 0"/>
      <mass value="0.166"/>
      <inertia ixx="0.002997972" ixy="0" ixz="-0.000141163"
               iyy="0.003014022" iyz="0" izz="3.2426e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 1.57079632679 0"/>
      <geometry><box size="0.2 0.016 0.016"/></geometry>
    </collision>
  </link>
  <joint name="FL_toe_fixed" type="fixed">
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <parent link="FL_lower"/>
    <child link="FL_toe"/>
  </joint>
  <link name="FL_toe">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>

  <!-- ============================== RR: rear right ============================== -->
  <joint name="RR_hip_joint" type="revolute">
    <origin xyz="-0.183 -0.047 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="RR_hip"/>
    <axis xyz="1 0 0"/>
    <dynamics damping="0" friction="0"/>
    <limit lower="-0.802851455917" upper="0.802851455917" effort="20" velocity="52.4"/>
  </joint>
  <link name="RR_hip">
    <inertial>
      <origin xyz="0.003311 -0.000635 3.1e-05" rpy="0 0 0"/>
      <mass value="0.696"/>
      <inertia ixx="0.000469246" ixy="-9.409e-06" ixz="3.42e-07"
               iyy="0.00080749" iyz="4.66e-07" izz="0.000552929"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.046" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="RR_hip_fixed" type="fixed">
    <origin xyz="0 -0.081 0" rpy="0 0 0"/>
    <parent link="RR_hip"/>
    <child link="RR_upper_shoulder"/>
  </joint>
  <link name="RR_upper_shoulder">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.041" length="0.032"/></geometry>
    </collision>
  </link>
  <joint name="RR_upper_joint" type="revolute">
    <origin xyz="0 -0.08505 0" rpy="0 0 0"/>
    <parent link="RR_hip"/>
    <child link="RR_upper"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0" friction="0"/>
    <limit lower="-1.0471975512" upper="4.18879020479" effort="55" velocity="28.6"/>
  </joint>
  <link name="RR_upper">
    <inertial>
      <origin xyz="-0.003237 0.022327 -0.027326" rpy="0 0 0"/>
      <mass value="1.013"/>
      <inertia ixx="0.005529065" ixy="-4.825e-06" ixz="0.000343869"
               iyy="0.005139339" iyz="-2.2448e-05" izz="0.001367788"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 1.57079632679 0"/>
      <geometry><box size="0.2 0.0245 0.034"/></geometry>
    </collision>
  </link>
  <joint name="RR_lower_joint" type="revolute">
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <parent link="RR_upper"/>
    <child link="RR_lower"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0" friction="0"/>
    <limit lower="-2.69653369433" upper="-0.916297857297" effort="55" velocity="28.6"/>
  </joint>
  <link name="RR_lower">
    <inertial>
      <origin xyz="0.006435 0 -0.107388" rpy="0 0 0"/>
      <mass value="0.166"/>
      <inertia ixx="0.002997972" ixy="0" ixz="-0.000141163"
               iyy="0.003014022" iyz="0" izz="3.2426e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 1.57079632679 0"/>
      <geometry><box size="0.2 0.016 0.016"/></geometry>
    </collision>
  </link>
  <joint name="RR_toe_fixed" type="fixed">
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <parent link="RR_lower"/>
    <child link="RR_toe"/>
  </joint>
  <link name="RR_toe">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>

  <!-- ============================== RL: rear left ============================== -->
  <joint name="RL_hip_joint" type="revolute">
    <origin xyz="-0.183 0.047 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="RL_hip"/>
    <axis xyz="1 0 0"/>
    <dynamics damping="0" friction="0"/>
    <limit lower="-0.802851455917" upper="0.802851455917" effort="20" velocity="52.4"/>
  </joint>
  <link name="RL_hip">
    <inertial>
      <origin xyz="0.003311 0.000635 3.1e-05" rpy="0 0 0"/>
      <mass value="0.696"/>
      <inertia ixx="0.000469246" ixy="9.409e-06" ixz="3.42e-07"
               iyy="0.00080749" iyz="-4.66e-07" izz="0.000552929"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.046" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="RL_hip_fixed" type="fixed">
    <origin xyz="0 0.081 0" rpy="0 0 0"/>
    <parent link="RL_hip"/>
    <child link="RL_upper_shoulder"/>
  </joint>
  <link name="RL_upper_shoulder">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.041" length="0.032"/></geometry>
    </collision>
  </link>
  <joint name="RL_upper_joint" type="revolute">
    <origin xyz="0 0.08505 0" rpy="0 0 0"/>
    <parent link="RL_hip"/>
    <child link="RL_upper"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0" friction="0"/>
    <limit lower="-1.0471975512" upper="4.18879020479" effort="55" velocity="28.6"/>
  </joint>
  <link name="RL_upper">
    <inertial>
      <origin xyz="-0.003237 -0.022327 -0.027326" rpy="0 0 0"/>
      <mass value="1.013"/>
      <inertia ixx="0.005529065" ixy="4.825e-06" ixz="0.000343869"
               iyy="0.005139339" iyz="2.2448e-05" izz="0.001367788"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 1.57079632679 0"/>
      <geometry><box size="0.2 0.0245 0.034"/></geometry>
    </collision>
  </link>
  <joint name="RL_lower_joint" type="revolute">
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <parent link="RL_upper"/>
    <child link="RL_lower"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0" friction="0"/>
    <limit lower="-2.69653369433" upper="-0.916297857297" effort="55" velocity="28.6"/>
  </joint>
  <link name="RL_lower">
    <inertial>
      <origin xyz="0.006435 0 -0.107388" rpy="0 0 0"/>
      <mass value="0.166"/>
      <inertia ixx="0.002997972" ixy="0" ixz="-0.000141163"
               iyy="0.003014022" iyz="0" izz="3.2426e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 1.57079632679 0"/>
      <geometry><box size="0.2 0.016 0.016"/></geometry>
    </collision>
  </link>
  <joint name="RL_toe_fixed" type="fixed">
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <parent link="RL_lower"/>
    <child link="RL_toe"/>
  </joint>
  <link name="RL_toe">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="9.6e-06" ixy="0" ixz="0" iyy="9.6e-06" iyz="0" izz="9.6e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>

</robot>
