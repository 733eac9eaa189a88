<?xml version="1.0"?>
<!-- A quadruped for bipedevo with elbows: docs/bodies/quadruped.urdf (a box trunk 3.2 x 1.6 x 0.4 and
     four of the paper's legs, each 1.6 + 1.6 ul with a sphere foot, the paper's joint limits and
     torque) whose front knees bend the other way (their axis reversed, the paper's limits kept): bent,
     a front knee points backward, as a forelimb's elbow does, and a hind knee forward (the paper's
     knee), so the knees point towards each other. Read with: bipedevo-master --body docs/bodies/quadruped-elbows.urdf -->
<robot name="quadruped-elbows">
  <bipedevo>
    <start xyz="0 0 3.4"/>
    <foot pair="front" side="left" link="front_left_foot"/>
    <foot pair="front" side="right" link="front_right_foot"/>
    <foot pair="hind" side="left" link="hind_left_foot"/>
    <foot pair="hind" side="right" link="hind_right_foot"/>
  </bipedevo>
  <link name="trunk">
    <inertial><origin xyz="0 0 0"/><mass value="4"/>
      <inertia ixx="0.90666666666666667" iyy="3.4666666666666667" izz="4.2666666666666667" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0"/><geometry><box size="3.2 1.6 0.4"/></geometry></collision>
  </link>
  <link name="front_left_hip"/>
  <joint name="front_left_hip_roll" type="revolute"><parent link="trunk"/><child link="front_left_hip"/>
    <origin xyz="1.4 0.6 0"/><axis xyz="-1 0 0"/>
    <limit lower="-0.31415926535897931" upper="0.26179938779914941" effort="150" velocity="0"/></joint>
  <link name="front_left_upper_leg">
    <inertial><origin xyz="0 0 -0.8"/><mass value="1.3"/>
      <inertia ixx="0.28201" iyy="0.28201" izz="0.00936" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.8"/><geometry><cylinder radius="0.12" length="1.6"/></geometry></collision>
    <collision><origin xyz="0 0 -1.6"/><geometry><sphere radius="0.2"/></geometry></collision>
  </link>
  <joint name="front_left_hip_pitch" type="revolute"><parent link="front_left_hip"/><child link="front_left_upper_leg"/>
    <origin xyz="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.44879895051282759" upper="0.44879895051282759" effort="150" velocity="0"/></joint>
  <link name="front_left_lower_leg">
    <inertial><origin xyz="0 0 -0.8"/><mass value="1.3"/>
      <inertia ixx="0.2837033333333333" iyy="0.2837033333333333" izz="0.01274" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.8"/><geometry><cylinder radius="0.14" length="1.6"/></geometry></collision>
  </link>
  <joint name="front_left_knee" type="revolute"><parent link="front_left_upper_leg"/><child link="front_left_lower_leg"/>
    <origin xyz="0 0 -1.6"/><axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="0" effort="150" velocity="0"/></joint>
  <link name="front_left_foot"><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.2"/></geometry></collision></link>
  <joint name="front_left_foot_fixed" type="fixed"><parent link="front_left_lower_leg"/><child link="front_left_foot"/><origin xyz="0 0 -1.6"/></joint>
  <link name="front_right_hip"/>
  <joint name="front_right_hip_roll" type="revolute"><parent link="trunk"/><child link="front_right_hip"/>
    <origin xyz="1.4 -0.6 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.31415926535897931" upper="0.26179938779914941" effort="150" velocity="0"/></joint>
  <link name="front_right_upper_leg">
    <inertial><origin xyz="0 0 -0.8"/><mass value="1.3"/>
      <inertia ixx="0.28201" iyy="0.28201" izz="0.00936" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.8"/><geometry><cylinder radius="0.12" length="1.6"/></geometry></collision>
    <collision><origin xyz="0 0 -1.6"/><geometry><sphere radius="0.2"/></geometry></collision>
  </link>
  <joint name="front_right_hip_pitch" type="revolute"><parent link="front_right_hip"/><child link="front_right_upper_leg"/>
    <origin xyz="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.44879895051282759" upper="0.44879895051282759" effort="150" velocity="0"/></joint>
  <link name="front_right_lower_leg">
    <inertial><origin xyz="0 0 -0.8"/><mass value="1.3"/>
      <inertia ixx="0.2837033333333333" iyy="0.2837033333333333" izz="0.01274" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.8"/><geometry><cylinder radius="0.14" length="1.6"/></geometry></collision>
  </link>
  <joint name="front_right_knee" type="revolute"><parent link="front_right_upper_leg"/><child link="front_right_lower_leg"/>
    <origin xyz="0 0 -1.6"/><axis xyz="0 1 0"/>
    <limit lower="-1.5707963267948966" upper="0" effort="150" velocity="0"/></joint>
  <link name="front_right_foot"><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.2"/></geometry></collision></link>
  <joint name="front_right_foot_fixed" type="fixed"><parent link="front_right_lower_leg"/><child link="front_right_foot"/><origin xyz="0 0 -1.6"/></joint>
  <link name="hind_left_hip"/>
  <joint name="hind_left_hip_roll" type="revolute"><parent link="trunk"/><child link="hind_left_hip"/>
    <origin xyz="-1.4 0.6 0"/><axis xyz="-1 0 0"/>
    <limit lower="-0.31415926535897931" upper="0.26179938779914941" effort="150" velocity="0"/></joint>
  <link name="hind_left_upper_leg">
    <inertial><origin xyz="0 0 -0.8"/><mass value="1.3"/>
      <inertia ixx="0.28201" iyy="0.28201" izz="0.00936" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.8"/><geometry><cylinder radius="0.12" length="1.6"/></geometry></collision>
    <collision><origin xyz="0 0 -1.6"/><geometry><sphere radius="0.2"/></geometry></collision>
  </link>
  <joint name="hind_left_hip_pitch" type="revolute"><parent link="hind_left_hip"/><child link="hind_left_upper_leg"/>
    <origin xyz="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.44879895051282759" upper="0.44879895051282759" effort="150" velocity="0"/></joint>
  <link name="hind_left_lower_leg">
    <inertial><origin xyz="0 0 -0.8"/><mass value="1.3"/>
      <inertia ixx="0.2837033333333333" iyy="0.2837033333333333" izz="0.01274" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.8"/><geometry><cylinder radius="0.14" length="1.6"/></geometry></collision>
  </link>
  <joint name="hind_left_knee" type="revolute"><parent link="hind_left_upper_leg"/><child link="hind_left_lower_leg"/>
    <origin xyz="0 0 -1.6"/><axis xyz="0 -1 0"/>
    <limit lower="-1.5707963267948966" upper="0" effort="150" velocity="0"/></joint>
  <link name="hind_left_foot"><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.2"/></geometry></collision></link>
  <joint name="hind_left_foot_fixed" type="fixed"><parent link="hind_left_lower_leg"/><child link="hind_left_foot"/><origin xyz="0 0 -1.6"/></joint>
  <link name="hind_right_hip"/>
  <joint name="hind_right_hip_roll" type="revolute"><parent link="trunk"/><child link="hind_right_hip"/>
    <origin xyz="-1.4 -0.6 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.31415926535897931" upper="0.26179938779914941" effort="150" velocity="0"/></joint>
  <link name="hind_right_upper_leg">
    <inertial><origin xyz="0 0 -0.8"/><mass value="1.3"/>
      <inertia ixx="0.28201" iyy="0.28201" izz="0.00936" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.8"/><geometry><cylinder radius="0.12" length="1.6"/></geometry></collision>
    <collision><origin xyz="0 0 -1.6"/><geometry><sphere radius="0.2"/></geometry></collision>
  </link>
  <joint name="hind_right_hip_pitch" type="revolute"><parent link="hind_right_hip"/><child link="hind_right_upper_leg"/>
    <origin xyz="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.44879895051282759" upper="0.44879895051282759" effort="150" velocity="0"/></joint>
  <link name="hind_right_lower_leg">
    <inertial><origin xyz="0 0 -0.8"/><mass value="1.3"/>
      <inertia ixx="0.2837033333333333" iyy="0.2837033333333333" izz="0.01274" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.8"/><geometry><cylinder radius="0.14" length="1.6"/></geometry></collision>
  </link>
  <joint name="hind_right_knee" type="revolute"><parent link="hind_right_upper_leg"/><child link="hind_right_lower_leg"/>
    <origin xyz="0 0 -1.6"/><axis xyz="0 -1 0"/>
    <limit lower="-1.5707963267948966" upper="0" effort="150" velocity="0"/></joint>
  <link name="hind_right_foot"><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.2"/></geometry></collision></link>
  <joint name="hind_right_foot_fixed" type="fixed"><parent link="hind_right_lower_leg"/><child link="hind_right_foot"/><origin xyz="0 0 -1.6"/></joint>
</robot>
