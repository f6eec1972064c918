<?xml version="1.0"?>
<!-- A small servo-driven pinch gripper, as a newcomer would describe one: a palm block,
     the tool point between the fingertips, and two sliding fingers on one lead screw
     (the second mimics the first). 60 mm stroke, 30 N, 60 mm/s of opening. -->
<robot name="pinch">
  <link name="pinch_palm">
    <inertial>
      <origin xyz="0 0 0.02"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0003"/>
    </inertial>
    <collision name="pinch_palm">
      <origin xyz="0 0 0.02"/>
      <geometry><box size="0.1 0.04 0.04"/></geometry>
    </collision>
  </link>
  <joint name="pinch_tool_joint" type="fixed">
    <parent link="pinch_palm"/>
    <child link="pinch_tool"/>
    <origin xyz="0 0 0.09"/>
  </joint>
  <link name="pinch_tool"/>
  <joint name="pinch_left_slide" type="prismatic">
    <parent link="pinch_tool"/>
    <child link="pinch_left_finger"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.03" effort="60" velocity="0.03"/>
  </joint>
  <link name="pinch_left_finger">
    <inertial>
      <origin xyz="0.005 0 -0.015"/>
      <mass value="0.02"/>
      <inertia ixx="2e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="5e-7"/>
    </inertial>
    <collision name="pinch_left_pad">
      <origin xyz="0.005 0 -0.015"/>
      <geometry><box size="0.01 0.018 0.05"/></geometry>
    </collision>
  </link>
  <joint name="pinch_right_slide" type="prismatic">
    <parent link="pinch_tool"/>
    <child link="pinch_right_finger"/>
    <origin rpy="0 0 3.14159265359"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.03" effort="60" velocity="0.03"/>
    <mimic joint="pinch_left_slide" multiplier="1" offset="0"/>
  </joint>
  <link name="pinch_right_finger">
    <inertial>
      <origin xyz="0.005 0 -0.015"/>
      <mass value="0.02"/>
      <inertia ixx="2e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="5e-7"/>
    </inertial>
    <collision name="pinch_right_pad">
      <origin xyz="0.005 0 -0.015"/>
      <geometry><box size="0.01 0.018 0.05"/></geometry>
    </collision>
  </link>
</robot>
