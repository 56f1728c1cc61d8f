<?xml version="1.0"?>
<!-- Robin: torso, two KUKA LWR 4+ arms, two Schunk SDH-2 hands, the KIT head.
     Written by tools/gen_robin_urdf.py from shared/design/robin-facts.md;
     do not edit by hand. Limits are the hard ones; the usable ones are 10 deg
     inside (src/robot). Meshes are our own (tools/mesh_gen). -->
<robot name="robin">
  <link name="torso">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/torso.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/torso.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.65"/><mass value="50"/><inertia ixx="8.08333333333" ixy="0" ixz="0" iyy="7.55208333333" iyz="0" izz="1.55208333333"/></inertial>
  </link>
  <joint name="left_arm_mount" type="fixed">
    <parent link="torso"/><child link="left_lwr_base"/>
    <origin xyz="0.05 0.25 1.25" rpy="0 2.35619449019 0"/>
  </joint>
  <link name="left_lwr_base">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_base.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_base.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.055"/><mass value="2"/><inertia ixx="0.00446666666667" ixy="0" ixz="0" iyy="0.00446666666667" iyz="0" izz="0.0049"/></inertial>
  </link>
  <joint name="left_a1" type="revolute">
    <parent link="left_lwr_base"/><child link="left_link1"/>
    <origin xyz="0 0 0.11" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="1.91986217719" effort="176"/>
  </joint>
  <link name="left_link1">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link1.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link1.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.10025"/><mass value="2"/><inertia ixx="0.00915004166667" ixy="0" ixz="0" iyy="0.00915004166667" iyz="0" izz="0.0049"/></inertial>
  </link>
  <joint name="left_a2" type="revolute">
    <parent link="left_link1"/><child link="left_link2"/>
    <origin xyz="0 0 0.2005" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="1.91986217719" effort="176"/>
  </joint>
  <link name="left_link2">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link2.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link2.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.1"/><mass value="2"/><inertia ixx="0.00911666666667" ixy="0" ixz="0" iyy="0.00911666666667" iyz="0" izz="0.0049"/></inertial>
  </link>
  <joint name="left_a3" type="revolute">
    <parent link="left_link2"/><child link="left_link3"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="2.23402144255" effort="100"/>
  </joint>
  <link name="left_link3">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link3.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link3.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.1"/><mass value="2"/><inertia ixx="0.00911666666667" ixy="0" ixz="0" iyy="0.00911666666667" iyz="0" izz="0.0049"/></inertial>
  </link>
  <joint name="left_a4" type="revolute">
    <parent link="left_link3"/><child link="left_link4"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="2.23402144255" effort="100"/>
  </joint>
  <link name="left_link4">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link4.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link4.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.1"/><mass value="2"/><inertia ixx="0.00911666666667" ixy="0" ixz="0" iyy="0.00911666666667" iyz="0" izz="0.0049"/></inertial>
  </link>
  <joint name="left_a5" type="revolute">
    <parent link="left_link4"/><child link="left_link5"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="3.56047167407" effort="100"/>
  </joint>
  <link name="left_link5">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link5.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link5.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.095"/><mass value="2"/><inertia ixx="0.00846666666667" ixy="0" ixz="0" iyy="0.00846666666667" iyz="0" izz="0.0049"/></inertial>
  </link>
  <joint name="left_a6" type="revolute">
    <parent link="left_link5"/><child link="left_link6"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="3.21140582367" effort="38"/>
  </joint>
  <link name="left_link6">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link6.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link6.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.039"/><mass value="2"/><inertia ixx="0.003464" ixy="0" ixz="0" iyy="0.003464" iyz="0" izz="0.0049"/></inertial>
  </link>
  <joint name="left_a7" type="revolute">
    <parent link="left_link6"/><child link="left_link7"/>
    <origin xyz="0 0 0.078" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="3.21140582367" effort="38"/>
  </joint>
  <link name="left_link7">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link7.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link7.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.015"/><mass value="0.3"/><inertia ixx="0.0001425" ixy="0" ixz="0" iyy="0.0001425" iyz="0" izz="0.00024"/></inertial>
  </link>
  <joint name="left_sdh_mount" type="fixed">
    <parent link="left_link7"/><child link="left_sdh_palm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="left_sdh_palm">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_palm.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_palm.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.03725"/><mass value="1"/><inertia ixx="0.00108752083333" ixy="0" ixz="0" iyy="0.00108752083333" iyz="0" izz="0.00125"/></inertial>
  </link>
  <joint name="left_grasp_frame" type="fixed">
    <parent link="left_sdh_palm"/><child link="left_grasp"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
  </joint>
  <link name="left_grasp">
  </link>
  <joint name="left_sdh_knuckle" type="revolute">
    <parent link="left_sdh_palm"/><child link="left_sdh_f1_base"/>
    <origin xyz="0.0190525588833 0.033 0.0745" rpy="0 0 4.18879020479"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="1.57079632679" velocity="1.57079632679" effort="5"/>
  </joint>
  <link name="left_sdh_f1_base">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_knuckle.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_knuckle.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.00825"/><mass value="0.05"/><inertia ixx="3.0875e-06" ixy="0" ixz="0" iyy="3.0875e-06" iyz="0" izz="3.90625e-06"/></inertial>
  </link>
  <joint name="left_sdh_f1_proximal_joint" type="revolute">
    <parent link="left_sdh_f1_base"/><child link="left_sdh_f1_proximal"/>
    <origin xyz="0 0 0.0165" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57079632679" upper="1.57079632679" velocity="1.57079632679" effort="5"/>
  </joint>
  <link name="left_sdh_f1_proximal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_proximal.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_proximal.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.04325"/><mass value="0.1"/><inertia ixx="6.48520833333e-05" ixy="0" ixz="0" iyy="6.48520833333e-05" iyz="0" izz="5e-06"/></inertial>
  </link>
  <joint name="left_sdh_f1_distal_joint" type="revolute">
    <parent link="left_sdh_f1_proximal"/><child link="left_sdh_f1_distal"/>
    <origin xyz="0 0 0.0865" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57079632679" upper="1.57079632679" velocity="1.57079632679" effort="5"/>
  </joint>
  <link name="left_sdh_f1_distal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_distal.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_distal.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.03425"/><mass value="0.08"/><inertia ixx="3.32816666667e-05" ixy="0" ixz="0" iyy="3.32816666667e-05" iyz="0" izz="4e-06"/></inertial>
  </link>
  <joint name="left_sdh_f1_tip_frame" type="fixed">
    <parent link="left_sdh_f1_distal"/><child link="left_sdh_f1_tip"/>
    <origin xyz="0 0 0.0685" rpy="0 0 0"/>
  </joint>
  <link name="left_sdh_f1_tip">
  </link>
  <joint name="left_sdh_f2_base_joint" type="fixed">
    <parent link="left_sdh_palm"/><child link="left_sdh_f2_base"/>
    <origin xyz="-0.0381051177665 0 0.0745" rpy="0 0 6.28318530718"/>
  </joint>
  <link name="left_sdh_f2_base">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_knuckle.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_knuckle.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.00825"/><mass value="0.05"/><inertia ixx="3.0875e-06" ixy="0" ixz="0" iyy="3.0875e-06" iyz="0" izz="3.90625e-06"/></inertial>
  </link>
  <joint name="left_sdh_f2_proximal_joint" type="revolute">
    <parent link="left_sdh_f2_base"/><child link="left_sdh_f2_proximal"/>
    <origin xyz="0 0 0.0165" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57079632679" upper="1.57079632679" velocity="1.57079632679" effort="5"/>
  </joint>
  <link name="left_sdh_f2_proximal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_proximal.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_proximal.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.04325"/><mass value="0.1"/><inertia ixx="6.48520833333e-05" ixy="0" ixz="0" iyy="6.48520833333e-05" iyz="0" izz="5e-06"/></inertial>
  </link>
  <joint name="left_sdh_f2_distal_joint" type="revolute">
    <parent link="left_sdh_f2_proximal"/><child link="left_sdh_f2_distal"/>
    <origin xyz="0 0 0.0865" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57079632679" upper="1.57079632679" velocity="1.57079632679" effort="5"/>
  </joint>
  <link name="left_sdh_f2_distal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_distal.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_distal.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.03425"/><mass value="0.08"/><inertia ixx="3.32816666667e-05" ixy="0" ixz="0" iyy="3.32816666667e-05" iyz="0" izz="4e-06"/></inertial>
  </link>
  <joint name="left_sdh_f2_tip_frame" type="fixed">
    <parent link="left_sdh_f2_distal"/><child link="left_sdh_f2_tip"/>
    <origin xyz="0 0 0.0685" rpy="0 0 0"/>
  </joint>
  <link name="left_sdh_f2_tip">
  </link>
  <joint name="left_sdh_f3_knuckle" type="revolute">
    <parent link="left_sdh_palm"/><child link="left_sdh_f3_base"/>
    <origin xyz="0.0190525588833 -0.033 0.0745" rpy="0 0 2.09439510239"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.57079632679" velocity="1.57079632679" effort="5"/>
    <mimic joint="left_sdh_knuckle" multiplier="1" offset="0"/>
  </joint>
  <link name="left_sdh_f3_base">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_knuckle.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_knuckle.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.00825"/><mass value="0.05"/><inertia ixx="3.0875e-06" ixy="0" ixz="0" iyy="3.0875e-06" iyz="0" izz="3.90625e-06"/></inertial>
  </link>
  <joint name="left_sdh_f3_proximal_joint" type="revolute">
    <parent link="left_sdh_f3_base"/><child link="left_sdh_f3_proximal"/>
    <origin xyz="0 0 0.0165" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57079632679" upper="1.57079632679" velocity="1.57079632679" effort="5"/>
  </joint>
  <link name="left_sdh_f3_proximal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_proximal.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_proximal.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.04325"/><mass value="0.1"/><inertia ixx="6.48520833333e-05" ixy="0" ixz="0" iyy="6.48520833333e-05" iyz="0" izz="5e-06"/></inertial>
  </link>
  <joint name="left_sdh_f3_distal_joint" type="revolute">
    <parent link="left_sdh_f3_proximal"/><child link="left_sdh_f3_distal"/>
    <origin xyz="0 0 0.0865" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57079632679" upper="1.57079632679" velocity="1.57079632679" effort="5"/>
  </joint>
  <link name="left_sdh_f3_distal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_distal.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_distal.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.03425"/><mass value="0.08"/><inertia ixx="3.32816666667e-05" ixy="0" ixz="0" iyy="3.32816666667e-05" iyz="0" izz="4e-06"/></inertial>
  </link>
  <joint name="left_sdh_f3_tip_frame" type="fixed">
    <parent link="left_sdh_f3_distal"/><child link="left_sdh_f3_tip"/>
    <origin xyz="0 0 0.0685" rpy="0 0 0"/>
  </joint>
  <link name="left_sdh_f3_tip">
  </link>
  <joint name="right_arm_mount" type="fixed">
    <parent link="torso"/><child link="right_lwr_base"/>
    <origin xyz="0.05 -0.25 1.25" rpy="0 2.35619449019 0"/>
  </joint>
  <link name="right_lwr_base">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_base.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_base.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.055"/><mass value="2"/><inertia ixx="0.00446666666667" ixy="0" ixz="0" iyy="0.00446666666667" iyz="0" izz="0.0049"/></inertial>
  </link>
  <joint name="right_a1" type="revolute">
    <parent link="right_lwr_base"/><child link="right_link1"/>
    <origin xyz="0 0 0.11" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="1.91986217719" effort="176"/>
  </joint>
  <link name="right_link1">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link1.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link1.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.10025"/><mass value="2"/><inertia ixx="0.00915004166667" ixy="0" ixz="0" iyy="0.00915004166667" iyz="0" izz="0.0049"/></inertial>
  </link>
  <joint name="right_a2" type="revolute">
    <parent link="right_link1"/><child link="right_link2"/>
    <origin xyz="0 0 0.2005" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="1.91986217719" effort="176"/>
  </joint>
  <link name="right_link2">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link2.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link2.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.1"/><mass value="2"/><inertia ixx="0.00911666666667" ixy="0" ixz="0" iyy="0.00911666666667" iyz="0" izz="0.0049"/></inertial>
  </link>
  <joint name="right_a3" type="revolute">
    <parent link="right_link2"/><child link="right_link3"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="2.23402144255" effort="100"/>
  </joint>
  <link name="right_link3">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link3.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link3.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.1"/><mass value="2"/><inertia ixx="0.00911666666667" ixy="0" ixz="0" iyy="0.00911666666667" iyz="0" izz="0.0049"/></inertial>
  </link>
  <joint name="right_a4" type="revolute">
    <parent link="right_link3"/><child link="right_link4"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="2.23402144255" effort="100"/>
  </joint>
  <link name="right_link4">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link4.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link4.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.1"/><mass value="2"/><inertia ixx="0.00911666666667" ixy="0" ixz="0" iyy="0.00911666666667" iyz="0" izz="0.0049"/></inertial>
  </link>
  <joint name="right_a5" type="revolute">
    <parent link="right_link4"/><child link="right_link5"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="3.56047167407" effort="100"/>
  </joint>
  <link name="right_link5">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link5.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link5.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.095"/><mass value="2"/><inertia ixx="0.00846666666667" ixy="0" ixz="0" iyy="0.00846666666667" iyz="0" izz="0.0049"/></inertial>
  </link>
  <joint name="right_a6" type="revolute">
    <parent link="right_link5"/><child link="right_link6"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.09439510239" upper="2.09439510239" velocity="3.21140582367" effort="38"/>
  </joint>
  <link name="right_link6">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link6.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link6.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.039"/><mass value="2"/><inertia ixx="0.003464" ixy="0" ixz="0" iyy="0.003464" iyz="0" izz="0.0049"/></inertial>
  </link>
  <joint name="right_a7" type="revolute">
    <parent link="right_link6"/><child link="right_link7"/>
    <origin xyz="0 0 0.078" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" velocity="3.21140582367" effort="38"/>
  </joint>
  <link name="right_link7">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link7.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/lwr_link7.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.015"/><mass value="0.3"/><inertia ixx="0.0001425" ixy="0" ixz="0" iyy="0.0001425" iyz="0" izz="0.00024"/></inertial>
  </link>
  <joint name="right_sdh_mount" type="fixed">
    <parent link="right_link7"/><child link="right_sdh_palm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="right_sdh_palm">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_palm.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_palm.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.03725"/><mass value="1"/><inertia ixx="0.00108752083333" ixy="0" ixz="0" iyy="0.00108752083333" iyz="0" izz="0.00125"/></inertial>
  </link>
  <joint name="right_grasp_frame" type="fixed">
    <parent link="right_sdh_palm"/><child link="right_grasp"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
  </joint>
  <link name="right_grasp">
  </link>
  <joint name="right_sdh_knuckle" type="revolute">
    <parent link="right_sdh_palm"/><child link="right_sdh_f1_base"/>
    <origin xyz="0.0190525588833 0.033 0.0745" rpy="0 0 4.18879020479"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="1.57079632679" velocity="1.57079632679" effort="5"/>
  </joint>
  <link name="right_sdh_f1_base">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_knuckle.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_knuckle.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.00825"/><mass value="0.05"/><inertia ixx="3.0875e-06" ixy="0" ixz="0" iyy="3.0875e-06" iyz="0" izz="3.90625e-06"/></inertial>
  </link>
  <joint name="right_sdh_f1_proximal_joint" type="revolute">
    <parent link="right_sdh_f1_base"/><child link="right_sdh_f1_proximal"/>
    <origin xyz="0 0 0.0165" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57079632679" upper="1.57079632679" velocity="1.57079632679" effort="5"/>
  </joint>
  <link name="right_sdh_f1_proximal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_proximal.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_proximal.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.04325"/><mass value="0.1"/><inertia ixx="6.48520833333e-05" ixy="0" ixz="0" iyy="6.48520833333e-05" iyz="0" izz="5e-06"/></inertial>
  </link>
  <joint name="right_sdh_f1_distal_joint" type="revolute">
    <parent link="right_sdh_f1_proximal"/><child link="right_sdh_f1_distal"/>
    <origin xyz="0 0 0.0865" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57079632679" upper="1.57079632679" velocity="1.57079632679" effort="5"/>
  </joint>
  <link name="right_sdh_f1_distal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_distal.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_distal.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.03425"/><mass value="0.08"/><inertia ixx="3.32816666667e-05" ixy="0" ixz="0" iyy="3.32816666667e-05" iyz="0" izz="4e-06"/></inertial>
  </link>
  <joint name="right_sdh_f1_tip_frame" type="fixed">
    <parent link="right_sdh_f1_distal"/><child link="right_sdh_f1_tip"/>
    <origin xyz="0 0 0.0685" rpy="0 0 0"/>
  </joint>
  <link name="right_sdh_f1_tip">
  </link>
  <joint name="right_sdh_f2_base_joint" type="fixed">
    <parent link="right_sdh_palm"/><child link="right_sdh_f2_base"/>
    <origin xyz="-0.0381051177665 0 0.0745" rpy="0 0 6.28318530718"/>
  </joint>
  <link name="right_sdh_f2_base">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_knuckle.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_knuckle.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.00825"/><mass value="0.05"/><inertia ixx="3.0875e-06" ixy="0" ixz="0" iyy="3.0875e-06" iyz="0" izz="3.90625e-06"/></inertial>
  </link>
  <joint name="right_sdh_f2_proximal_joint" type="revolute">
    <parent link="right_sdh_f2_base"/><child link="right_sdh_f2_proximal"/>
    <origin xyz="0 0 0.0165" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57079632679" upper="1.57079632679" velocity="1.57079632679" effort="5"/>
  </joint>
  <link name="right_sdh_f2_proximal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_proximal.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_proximal.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.04325"/><mass value="0.1"/><inertia ixx="6.48520833333e-05" ixy="0" ixz="0" iyy="6.48520833333e-05" iyz="0" izz="5e-06"/></inertial>
  </link>
  <joint name="right_sdh_f2_distal_joint" type="revolute">
    <parent link="right_sdh_f2_proximal"/><child link="right_sdh_f2_distal"/>
    <origin xyz="0 0 0.0865" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57079632679" upper="1.57079632679" velocity="1.57079632679" effort="5"/>
  </joint>
  <link name="right_sdh_f2_distal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_distal.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_distal.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.03425"/><mass value="0.08"/><inertia ixx="3.32816666667e-05" ixy="0" ixz="0" iyy="3.32816666667e-05" iyz="0" izz="4e-06"/></inertial>
  </link>
  <joint name="right_sdh_f2_tip_frame" type="fixed">
    <parent link="right_sdh_f2_distal"/><child link="right_sdh_f2_tip"/>
    <origin xyz="0 0 0.0685" rpy="0 0 0"/>
  </joint>
  <link name="right_sdh_f2_tip">
  </link>
  <joint name="right_sdh_f3_knuckle" type="revolute">
    <parent link="right_sdh_palm"/><child link="right_sdh_f3_base"/>
    <origin xyz="0.0190525588833 -0.033 0.0745" rpy="0 0 2.09439510239"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.57079632679" velocity="1.57079632679" effort="5"/>
    <mimic joint="right_sdh_knuckle" multiplier="1" offset="0"/>
  </joint>
  <link name="right_sdh_f3_base">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_knuckle.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_knuckle.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.00825"/><mass value="0.05"/><inertia ixx="3.0875e-06" ixy="0" ixz="0" iyy="3.0875e-06" iyz="0" izz="3.90625e-06"/></inertial>
  </link>
  <joint name="right_sdh_f3_proximal_joint" type="revolute">
    <parent link="right_sdh_f3_base"/><child link="right_sdh_f3_proximal"/>
    <origin xyz="0 0 0.0165" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57079632679" upper="1.57079632679" velocity="1.57079632679" effort="5"/>
  </joint>
  <link name="right_sdh_f3_proximal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_proximal.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_proximal.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.04325"/><mass value="0.1"/><inertia ixx="6.48520833333e-05" ixy="0" ixz="0" iyy="6.48520833333e-05" iyz="0" izz="5e-06"/></inertial>
  </link>
  <joint name="right_sdh_f3_distal_joint" type="revolute">
    <parent link="right_sdh_f3_proximal"/><child link="right_sdh_f3_distal"/>
    <origin xyz="0 0 0.0865" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57079632679" upper="1.57079632679" velocity="1.57079632679" effort="5"/>
  </joint>
  <link name="right_sdh_f3_distal">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_distal.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/sdh_distal.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.03425"/><mass value="0.08"/><inertia ixx="3.32816666667e-05" ixy="0" ixz="0" iyy="3.32816666667e-05" iyz="0" izz="4e-06"/></inertial>
  </link>
  <joint name="right_sdh_f3_tip_frame" type="fixed">
    <parent link="right_sdh_f3_distal"/><child link="right_sdh_f3_tip"/>
    <origin xyz="0 0 0.0685" rpy="0 0 0"/>
  </joint>
  <link name="right_sdh_f3_tip">
  </link>
  <joint name="neck_mount" type="fixed">
    <parent link="torso"/><child link="neck_base"/>
    <origin xyz="0 0 1.3" rpy="0 0 0"/>
  </joint>
  <link name="neck_base">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/kit_neck.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/kit_neck.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.01"/><mass value="0.5"/><inertia ixx="0.000216666666667" ixy="0" ixz="0" iyy="0.000216666666667" iyz="0" izz="0.0004"/></inertial>
  </link>
  <joint name="neck_pitch_lower" type="revolute">
    <parent link="neck_base"/><child link="neck_link1"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.785398163397" upper="0.785398163397" velocity="1.74532925199" effort="10"/>
  </joint>
  <link name="neck_link1">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0.00018" ixy="0" ixz="0" iyy="0.00018" iyz="0" izz="0.00018"/></inertial>
  </link>
  <joint name="neck_roll" type="revolute">
    <parent link="neck_link1"/><child link="neck_link2"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.785398163397" upper="0.785398163397" velocity="1.74532925199" effort="10"/>
  </joint>
  <link name="neck_link2">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0.00018" ixy="0" ixz="0" iyy="0.00018" iyz="0" izz="0.00018"/></inertial>
  </link>
  <joint name="neck_yaw" type="revolute">
    <parent link="neck_link2"/><child link="neck_link3"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398163397" upper="0.785398163397" velocity="1.74532925199" effort="10"/>
  </joint>
  <link name="neck_link3">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0.00018" ixy="0" ixz="0" iyy="0.00018" iyz="0" izz="0.00018"/></inertial>
  </link>
  <joint name="neck_pitch_upper" type="revolute">
    <parent link="neck_link3"/><child link="head"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.785398163397" upper="0.785398163397" velocity="1.74532925199" effort="10"/>
  </joint>
  <link name="head">
    <visual><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/kit_head.glb"/></geometry></visual>
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/kit_head.glb"/></geometry></collision>
    <inertial><origin xyz="0 0 0.1"/><mass value="0.5"/><inertia ixx="0.00333333333333" ixy="0" ixz="0" iyy="0.00333333333333" iyz="0" izz="0.00333333333333"/></inertial>
  </link>
  <joint name="eyes_tilt" type="revolute">
    <parent link="head"/><child link="eyes"/>
    <origin xyz="0.09 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.523598775598" upper="0.785398163397" velocity="3.49065850399" effort="2"/>
  </joint>
  <link name="eyes">
    <inertial><origin xyz="0 0 0"/><mass value="0.05"/><inertia ixx="8e-06" ixy="0" ixz="0" iyy="8e-06" iyz="0" izz="8e-06"/></inertial>
  </link>
  <joint name="left_eye_pan" type="revolute">
    <parent link="eyes"/><child link="left_eye"/>
    <origin xyz="0 0.0465 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523598775598" upper="0.523598775598" velocity="3.49065850399" effort="1"/>
  </joint>
  <link name="left_eye">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/kit_eye.glb"/></geometry></visual>
    <inertial><origin xyz="0 0 0"/><mass value="0.02"/><inertia ixx="1.8e-06" ixy="0" ixz="0" iyy="1.8e-06" iyz="0" izz="1.8e-06"/></inertial>
  </link>
  <joint name="left_eye_camera_frame" type="fixed">
    <parent link="left_eye"/><child link="left_eye_camera"/>
    <origin xyz="0 0 0" rpy="-1.57079632679 0 -1.57079632679"/>
  </joint>
  <link name="left_eye_camera">
  </link>
  <joint name="right_eye_pan" type="revolute">
    <parent link="eyes"/><child link="right_eye"/>
    <origin xyz="0 -0.0465 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.523598775598" upper="0.523598775598" velocity="3.49065850399" effort="1"/>
  </joint>
  <link name="right_eye">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://pilsim/assets/meshes/kit_eye.glb"/></geometry></visual>
    <inertial><origin xyz="0 0 0"/><mass value="0.02"/><inertia ixx="1.8e-06" ixy="0" ixz="0" iyy="1.8e-06" iyz="0" izz="1.8e-06"/></inertial>
  </link>
  <joint name="right_eye_camera_frame" type="fixed">
    <parent link="right_eye"/><child link="right_eye_camera"/>
    <origin xyz="0 0 0" rpy="-1.57079632679 0 -1.57079632679"/>
  </joint>
  <link name="right_eye_camera">
  </link>
</robot>
