<?xml version="1.0"?>
<!-- A two-axis arm with a two-finger gripper: a small tree. The wrist flange
     and the palm are welded to the forearm by fixed joints (their mass merges
     into it); the two fingers slide on the palm, the right one mimicking the
     left. Joint axes are not all z, and the inertial frames are turned. -->
<robot name="arm-gripper">
  <link name="base"/>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.017" ixy="0" ixz="0" iyy="0.017" iyz="0" izz="0.002"/>
    </inertial>
    <visual><geometry><mesh filename="package://never/read/upper_arm.stl"/></geometry></visual>
  </link>
  <link name="forearm">
    <inertial>
      <origin xyz="0.12 0 0" rpy="0 0.3 0.1"/>
      <mass value="1.2"/>
      <inertia ixx="0.001" ixy="0.0001" ixz="0" iyy="0.006" iyz="0" izz="0.006"/>
    </inertial>
  </link>
  <link name="flange">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0.2 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <link name="finger_left">
    <inertial>
      <origin xyz="0 0.01 0.03" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.00002" ixy="0" ixz="0" iyy="0.00002" iyz="0" izz="0.000005"/>
    </inertial>
  </link>
  <link name="finger_right">
    <inertial>
      <origin xyz="0 -0.01 0.03" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.00002" ixy="0" ixz="0" iyy="0.00002" iyz="0" izz="0.000005"/>
    </inertial>
  </link>

  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="50" velocity="3"/>
    <dynamics damping="0.5" friction="0.2"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 0.3" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0.6 0.8"/>
    <dynamics damping="0.3"/>
  </joint>
  <joint name="wrist_flange" type="fixed">
    <parent link="forearm"/>
    <child link="flange"/>
    <origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <joint name="palm_mount" type="fixed">
    <parent link="flange"/>
    <child link="palm"/>
    <origin xyz="0 0 0.02" rpy="0 0 0.5"/>
  </joint>
  <joint name="finger_left_joint" type="prismatic">
    <parent link="palm"/>
    <child link="finger_left"/>
    <origin xyz="0 0.02 0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>
  <joint name="finger_right_joint" type="prismatic">
    <parent link="palm"/>
    <child link="finger_right"/>
    <origin xyz="0 -0.02 0.06" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
    <mimic joint="finger_left_joint" multiplier="1" offset="0"/>
  </joint>
</robot>
