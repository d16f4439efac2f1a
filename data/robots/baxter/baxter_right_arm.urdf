<?xml version="1.0"?>
<!--
  Baxter torso + pedestal + right arm + electric parallel gripper, for the skillseq ODE testbed.
  Written for this project from the numbers in shared/facts/baxter.md (Rethink final xacro /
  ROS 2 port values); it is not a copy of any upstream URDF.

  Frames and scene conventions
  - Root link `base` = Baxter torso frame = the project's world frame: +x forward, +y to the
    robot's left, z up. Units: m, rad, kg, kg m^2, N m, N.
  - Floor at z = -0.93: the base frame is 0.93 m above the floor (Gazebo spawn height
    `spawn_model -z 0.93`, fact sheet section 4).
  - Table top at z = -0.155: 0.775 m above the floor, the same as the Gazebo cafe_table
    (workspace.md section 0).
  - Joint origins: child frame in parent frame, rpy applied as Rz(yaw) Ry(pitch) Rx(roll).
    Inertia about the COM, in the link frame. Cylinders lie along the local z, length = full length.

  Simplifications relative to the published model
  - Massless dummy frames are merged into their parents (ODE stability):
    right_arm_mount (torso -> mount -> s0 composed into the right_s0 origin),
    right_upper_elbow_visual / right_upper_forearm_visual (the upper-arm and forearm tubes become
    extra collisions of right_lower_shoulder / right_lower_elbow with composed origins),
    collision_head_link_1/2 (the two head spheres become collisions of torso),
    r_gripper_{l,r}_finger_tip (the hard-tip boxes become collisions of the fingers).
  - Sensor frames (torso/arm itb, hand camera, hand range, accelerometer) are dropped.
  - Torso and pedestal collisions are our own primitives (the published ones are meshes).
  - Arm joint limits: final xacro row (vel 1.5 / 4.0 rad/s, effort 50 / 15 N m, s1 = 50).
-->
<robot name="baxter_right_arm">

  <material name="baxter_dark_grey"><color rgba="0.20 0.20 0.22 1.0"/></material>
  <material name="baxter_black"><color rgba="0.08 0.08 0.08 1.0"/></material>
  <material name="baxter_red"><color rgba="0.62 0.08 0.08 1.0"/></material>
  <material name="baxter_silver"><color rgba="0.75 0.75 0.78 1.0"/></material>
  <material name="pedestal_light_grey"><color rgba="0.78 0.78 0.76 1.0"/></material>

  <!-- ================= base / torso / pedestal ================= -->

  <link name="base"/>

  <joint name="torso_t0" type="fixed">
    <parent link="base"/>
    <child link="torso"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- Torso collision: a GUESSED box x in [-0.20, 0.12], |y| <= 0.16, z in [-0.40, 0.70]
       (workspace.md section 1; no primitive torso was published). With this box the lower-shoulder
       cylinder touches the torso for s0 > 0.5, an artefact of the guess (workspace.md).
       Head spheres: collision_head_link_1/2 are fixed to base at (0.11, 0, 0.75) with sphere
       origins (-0.07, -/+0.04, 0) -> centres (0.04, -/+0.04, 0.75), r 0.22. -->
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="35.336455"/>
      <inertia ixx="1.849155" ixy="-0.000354" ixz="-0.154188" iyy="1.662671" iyz="0.003292" izz="0.802239"/>
    </inertial>
    <visual>
      <origin xyz="-0.04 0 0.15" rpy="0 0 0"/>
      <geometry><box size="0.32 0.32 1.10"/></geometry>
      <material name="baxter_dark_grey"><color rgba="0.20 0.20 0.22 1.0"/></material>
    </visual>
    <visual>
      <origin xyz="0.04 -0.04 0.75" rpy="0 0 0"/>
      <geometry><sphere radius="0.22"/></geometry>
      <material name="baxter_dark_grey"><color rgba="0.20 0.20 0.22 1.0"/></material>
    </visual>
    <visual>
      <origin xyz="0.04 0.04 0.75" rpy="0 0 0"/>
      <geometry><sphere radius="0.22"/></geometry>
      <material name="baxter_dark_grey"><color rgba="0.20 0.20 0.22 1.0"/></material>
    </visual>
    <collision name="torso_box">
      <origin xyz="-0.04 0 0.15" rpy="0 0 0"/>
      <geometry><box size="0.32 0.32 1.10"/></geometry>
    </collision>
    <collision name="head_sphere_1">
      <origin xyz="0.04 -0.04 0.75" rpy="0 0 0"/>
      <geometry><sphere radius="0.22"/></geometry>
    </collision>
    <collision name="head_sphere_2">
      <origin xyz="0.04 0.04 0.75" rpy="0 0 0"/>
      <geometry><sphere radius="0.22"/></geometry>
    </collision>
  </link>

  <joint name="pedestal_fixed" type="fixed">
    <parent link="base"/>
    <child link="pedestal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- Pedestal collision: the early URDF's base box 0.92 x 0.83 x 0.30 at (-0.04, 0, -0.775)
       (z -0.925 ... -0.625) plus a column cylinder r 0.165, length 0.50 at (0, 0, -0.35)
       (z -0.60 ... -0.10; robosuite's column radius and half-length), which reaches up into the
       torso box. The published final pedestal collision is a mesh. -->
  <link name="pedestal">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="60.86397744"/>
      <inertia ixx="5.0635929" ixy="0.00103417" ixz="0.80199628" iyy="6.08689388" iyz="0.00105311" izz="4.96191932"/>
    </inertial>
    <visual>
      <origin xyz="-0.04 0 -0.775" rpy="0 0 0"/>
      <geometry><box size="0.92 0.83 0.30"/></geometry>
      <material name="pedestal_light_grey"><color rgba="0.78 0.78 0.76 1.0"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 -0.35" rpy="0 0 0"/>
      <geometry><cylinder radius="0.165" length="0.50"/></geometry>
      <material name="pedestal_light_grey"><color rgba="0.78 0.78 0.76 1.0"/></material>
    </visual>
    <collision name="pedestal_base_box">
      <origin xyz="-0.04 0 -0.775" rpy="0 0 0"/>
      <geometry><box size="0.92 0.83 0.30"/></geometry>
    </collision>
    <collision name="pedestal_column">
      <origin xyz="0 0 -0.35" rpy="0 0 0"/>
      <geometry><cylinder radius="0.165" length="0.50"/></geometry>
    </collision>
  </link>

  <!-- ================= right arm ================= -->

  <!-- right_s0 origin = torso->right_arm_mount (xyz 0.024645 -0.219645 0.118588, rpy 0 0 -0.7854)
       composed with mount->upper_shoulder (xyz 0.055695 0 0.011038, rpy 0 0 0):
       xyz = mount xyz + Rz(-0.7854) (0.055695, 0, 0.011038). -->
  <joint name="right_s0" type="revolute">
    <parent link="torso"/>
    <child link="right_upper_shoulder"/>
    <origin xyz="0.0640272398485 -0.259027384508 0.129626" rpy="0 0 -0.7854"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.70167993878" upper="1.70167993878" velocity="1.5" effort="50"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>

  <link name="right_upper_shoulder">
    <inertial>
      <origin xyz="0.01783 0.00086 0.19127" rpy="0 0 0"/>
      <mass value="5.70044"/>
      <inertia ixx="0.04709102262" ixy="0.00012787556" ixz="0.00614870039" iyy="0.03766976455" iyz="0.00078086899" izz="0.03595988478"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2722"/></geometry>
      <material name="baxter_red"><color rgba="0.62 0.08 0.08 1.0"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.1361" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2722"/></geometry>
    </collision>
  </link>

  <joint name="right_s1" type="revolute">
    <parent link="right_upper_shoulder"/>
    <child link="right_lower_shoulder"/>
    <origin xyz="0.069 0 0.27035" rpy="-1.5707963267949 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.147" upper="1.047" velocity="1.5" effort="50"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>

  <!-- Second collision = upper-arm tube, merged from right_upper_elbow_visual:
       fixed joint (0.107 0 0, rpy pi/2 0 pi/2) o cylinder origin (0 0 0.1365)
       -> centre (0.2435 0 0), rpy pi/2 0 pi/2 (cylinder axis along this link's x). -->
  <link name="right_lower_shoulder">
    <inertial>
      <origin xyz="0.06845 0.00269 -0.00529" rpy="0 0 0"/>
      <mass value="3.22698"/>
      <inertia ixx="0.01175209419" ixy="-0.00030096398" ixz="0.00207675762" iyy="0.0278859752" iyz="-0.00018821993" izz="0.02078749298"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="baxter_dark_grey"><color rgba="0.20 0.20 0.22 1.0"/></material>
    </visual>
    <visual>
      <origin xyz="0.2435 0 0" rpy="1.5707963267949 0 1.5707963267949"/>
      <geometry><cylinder radius="0.06" length="0.273"/></geometry>
      <material name="baxter_dark_grey"><color rgba="0.20 0.20 0.22 1.0"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
    <collision name="upper_arm_tube">
      <origin xyz="0.2435 0 0" rpy="1.5707963267949 0 1.5707963267949"/>
      <geometry><cylinder radius="0.06" length="0.273"/></geometry>
    </collision>
  </link>

  <joint name="right_e0" type="revolute">
    <parent link="right_lower_shoulder"/>
    <child link="right_upper_elbow"/>
    <origin xyz="0.102 0 0" rpy="1.5707963267949 0 1.5707963267949"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05417993878" upper="3.05417993878" velocity="1.5" effort="50"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>

  <link name="right_upper_elbow">
    <inertial>
      <origin xyz="-0.00276 0.00132 0.18086" rpy="0 0 0"/>
      <mass value="4.31272"/>
      <inertia ixx="0.02661733557" ixy="0.00029270634" ixz="0.00392189887" iyy="0.02844355207" iyz="0.0010838933" izz="0.01248008322"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0535" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.107"/></geometry>
      <material name="baxter_red"><color rgba="0.62 0.08 0.08 1.0"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0535" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.107"/></geometry>
    </collision>
  </link>

  <joint name="right_e1" type="revolute">
    <parent link="right_upper_elbow"/>
    <child link="right_lower_elbow"/>
    <origin xyz="0.069 0 0.26242" rpy="-1.5707963267949 -1.5707963267949 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="2.618" velocity="1.5" effort="50"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>

  <!-- Second collision = forearm tube, merged from right_upper_forearm_visual:
       fixed joint (0.088 0 0, rpy pi/2 0 pi/2) o cylinder origin (0 0 0.136)
       -> centre (0.224 0 0), rpy pi/2 0 pi/2 (cylinder axis along this link's x). -->
  <link name="right_lower_elbow">
    <inertial>
      <origin xyz="0.02611 0.00159 -0.01117" rpy="0 0 0"/>
      <mass value="2.07206"/>
      <inertia ixx="0.00711582686" ixy="0.00036036173" ixz="0.0007459496" iyy="0.01318227876" iyz="-0.00019663418" izz="0.00926852064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.10"/></geometry>
      <material name="baxter_dark_grey"><color rgba="0.20 0.20 0.22 1.0"/></material>
    </visual>
    <visual>
      <origin xyz="0.224 0 0" rpy="1.5707963267949 0 1.5707963267949"/>
      <geometry><cylinder radius="0.06" length="0.272"/></geometry>
      <material name="baxter_dark_grey"><color rgba="0.20 0.20 0.22 1.0"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.10"/></geometry>
    </collision>
    <collision name="forearm_tube">
      <origin xyz="0.224 0 0" rpy="1.5707963267949 0 1.5707963267949"/>
      <geometry><cylinder radius="0.06" length="0.272"/></geometry>
    </collision>
  </link>

  <joint name="right_w0" type="revolute">
    <parent link="right_lower_elbow"/>
    <child link="right_upper_forearm"/>
    <origin xyz="0.10359 0 0" rpy="1.5707963267949 0 1.5707963267949"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" velocity="4.0" effort="15"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>

  <link name="right_upper_forearm">
    <inertial>
      <origin xyz="-0.00168 0.0046 0.13952" rpy="0 0 0"/>
      <mass value="2.24665"/>
      <inertia ixx="0.01667742825" ixy="0.00018403705" ixz="0.00018657629" iyy="0.01675457264" iyz="-0.00064732352" izz="0.0037463115"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.044" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.088"/></geometry>
      <material name="baxter_black"><color rgba="0.08 0.08 0.08 1.0"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.044" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.088"/></geometry>
    </collision>
  </link>

  <joint name="right_w1" type="revolute">
    <parent link="right_upper_forearm"/>
    <child link="right_lower_forearm"/>
    <origin xyz="0.01 0 0.2707" rpy="-1.5707963267949 -1.5707963267949 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57079632679" upper="2.094" velocity="4.0" effort="15"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>

  <link name="right_lower_forearm">
    <inertial>
      <origin xyz="0.06041 0.00697 0.006" rpy="0 0 0"/>
      <mass value="1.60979"/>
      <inertia ixx="0.00387607152" ixy="-0.00044384784" ixz="-0.00021115038" iyy="0.00700537914" iyz="0.00015348067" izz="0.0055275524"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.10"/></geometry>
      <material name="baxter_dark_grey"><color rgba="0.20 0.20 0.22 1.0"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.10"/></geometry>
    </collision>
  </link>

  <joint name="right_w2" type="revolute">
    <parent link="right_lower_forearm"/>
    <child link="right_wrist"/>
    <origin xyz="0.115975 0 0" rpy="1.5707963267949 0 1.5707963267949"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" velocity="4.0" effort="15"/>
    <dynamics damping="0.7" friction="0.0"/>
  </joint>

  <link name="right_wrist">
    <inertial>
      <origin xyz="0.00198 0.00125 0.01855" rpy="0 0 0"/>
      <mass value="0.35093"/>
      <inertia ixx="0.00025289155" ixy="0.00000575311" ixz="-0.00000159345" iyy="0.0002688601" iyz="-0.00000519818" izz="0.0003074118"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.165"/></geometry>
      <material name="baxter_black"><color rgba="0.08 0.08 0.08 1.0"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.165"/></geometry>
    </collision>
  </link>

  <joint name="right_hand" type="fixed">
    <parent link="right_wrist"/>
    <child link="right_hand"/>
    <origin xyz="0 0 0.11355" rpy="0 0 0"/>
  </joint>

  <link name="right_hand">
    <inertial>
      <origin xyz="0.01093 0.00042 -0.01532" rpy="0 0 0"/>
      <mass value="0.19125"/>
      <inertia ixx="0.00017588" ixy="0.00000147073" ixz="0.0000243633" iyy="0.00021166377" iyz="0.00000172689" izz="0.00023745397"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0232" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0464"/></geometry>
      <material name="baxter_black"><color rgba="0.08 0.08 0.08 1.0"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0232" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0464"/></geometry>
    </collision>
  </link>

  <!-- ================= electric parallel gripper ================= -->

  <joint name="right_gripper_base" type="fixed">
    <parent link="right_hand"/>
    <child link="right_gripper_base"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
  </joint>

  <!-- Gripper base: collision cylinder r 0.029, L 0.10 with rpy -pi/2 pi 0, so its axis lies along
       the link's y (the finger-travel direction). The published inertia (0.3 kg, 2e-8/3e-8/2e-8) is a
       placeholder; here: mass 0.3 kg, solid-cylinder inertia of that cylinder, written in the LINK
       frame (origin rpy 0): ixx = izz = m (3 r^2 + L^2) / 12 = 3.13075e-4, iyy = m r^2 / 2 = 1.2615e-4. -->
  <link name="right_gripper_base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="3.13075e-4" ixy="0" ixz="0" iyy="1.2615e-4" iyz="0" izz="3.13075e-4"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="-1.5707963267949 3.14159265358979 0"/>
      <geometry><cylinder radius="0.029" length="0.10"/></geometry>
      <material name="baxter_silver"><color rgba="0.75 0.75 0.78 1.0"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="-1.5707963267949 3.14159265358979 0"/>
      <geometry><cylinder radius="0.029" length="0.10"/></geometry>
    </collision>
  </link>

  <!-- TCP frame (massless, no inertial): finger_length + 0.02 = 0.095 past the gripper base. -->
  <joint name="right_endpoint" type="fixed">
    <parent link="right_gripper_base"/>
    <child link="right_gripper"/>
    <origin xyz="0 0 0.095" rpy="0 0 0"/>
  </joint>

  <link name="right_gripper"/>

  <!-- Fingers: standard_narrow fingers with basic_hard_tip tips, inner grasp, in SLOT 2:
       l_off = (2-1) 0.0095 - 0.011 = -0.0015, r_off = +0.0015.
       Slot choice: the block is a 0.04 m cube; slot 1's hard tips open only to 38.7 mm, slot 2 gives
       16 ... 58 mm between the tip faces (9 mm margin per side around the cube), and 16 mm closed still
       grips the 22.5 mm handle bar; ode-contacts.md measured its grasps with slot 2.
       q = 0 is closed (tip gap 16 mm, pad gap 18 mm); the left finger opens with +q, the right one
       with -q (mirrored range; our ODE code mirrors the right finger).
       Each finger link carries two collision boxes:
         pad  (standard_narrow) 0.01 x 0.0135 x 0.075 at (0, 0.01725 reflect, 0.04), yaw -pi/2 (reflect+1)
         tip  (basic_hard_tip)  0.016 x 0.0065 x 0.037: tip frame (0, 0.01725 reflect, 0.075)
              + box origin (0, -0.0045 g, -0.015), g = reflect, yaw pi (g+1)/2
              -> (0, 0.01275 reflect, 0.06), yaw pi (l) / 0 (r).
       reflect = +1 (l), -1 (r). The knuckle box is skipped: it sits next to the gripper base and never
       touches objects. Finger inertial: 0.03 kg (finger 0.02 + tip 0.01), box inertia of the
       0.01 x 0.0135 x 0.075 pad box, COM at the pad centre (the published 0.01 kg m^2 are placeholders). -->
  <joint name="r_gripper_l_finger_joint" type="prismatic">
    <parent link="right_gripper_base"/>
    <child link="r_gripper_l_finger"/>
    <origin xyz="0 -0.0015 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.020833" effort="20" velocity="5.0"/>
  </joint>

  <link name="r_gripper_l_finger">
    <inertial>
      <origin xyz="0 0.01725 0.04" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="1.4518125e-5" ixy="0" ixz="0" iyy="1.43125e-5" iyz="0" izz="7.05625e-7"/>
    </inertial>
    <visual>
      <origin xyz="0 0.01725 0.04" rpy="0 0 -3.14159265358979"/>
      <geometry><box size="0.01 0.0135 0.075"/></geometry>
      <material name="baxter_silver"><color rgba="0.75 0.75 0.78 1.0"/></material>
    </visual>
    <visual>
      <origin xyz="0 0.01275 0.06" rpy="0 0 3.14159265358979"/>
      <geometry><box size="0.016 0.0065 0.037"/></geometry>
      <material name="baxter_black"><color rgba="0.08 0.08 0.08 1.0"/></material>
    </visual>
    <collision name="pad">
      <origin xyz="0 0.01725 0.04" rpy="0 0 -3.14159265358979"/>
      <geometry><box size="0.01 0.0135 0.075"/></geometry>
    </collision>
    <collision name="hard_tip">
      <origin xyz="0 0.01275 0.06" rpy="0 0 3.14159265358979"/>
      <geometry><box size="0.016 0.0065 0.037"/></geometry>
    </collision>
  </link>

  <joint name="r_gripper_r_finger_joint" type="prismatic">
    <parent link="right_gripper_base"/>
    <child link="r_gripper_r_finger"/>
    <origin xyz="0 0.0015 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.020833" upper="0.0" effort="20" velocity="5.0"/>
    <mimic joint="r_gripper_l_finger_joint" multiplier="-1" offset="0"/>
  </joint>

  <link name="r_gripper_r_finger">
    <inertial>
      <origin xyz="0 -0.01725 0.04" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="1.4518125e-5" ixy="0" ixz="0" iyy="1.43125e-5" iyz="0" izz="7.05625e-7"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.01725 0.04" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0135 0.075"/></geometry>
      <material name="baxter_silver"><color rgba="0.75 0.75 0.78 1.0"/></material>
    </visual>
    <visual>
      <origin xyz="0 -0.01275 0.06" rpy="0 0 0"/>
      <geometry><box size="0.016 0.0065 0.037"/></geometry>
      <material name="baxter_black"><color rgba="0.08 0.08 0.08 1.0"/></material>
    </visual>
    <collision name="pad">
      <origin xyz="0 -0.01725 0.04" rpy="0 0 0"/>
      <geometry><box size="0.01 0.0135 0.075"/></geometry>
    </collision>
    <collision name="hard_tip">
      <origin xyz="0 -0.01275 0.06" rpy="0 0 0"/>
      <geometry><box size="0.016 0.0065 0.037"/></geometry>
    </collision>
  </link>

</robot>
