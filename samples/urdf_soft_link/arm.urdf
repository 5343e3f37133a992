<?xml version="1.0"?>
<!-- samples/urdf_soft_link/arm.urdf: written by make_geometry.py -->
<robot name="soft_forearm_arm">
  <link name="base_link">
    <inertial><origin xyz="0 0 0.05"/><mass value="3.0"/><inertia ixx="0.005" iyy="0.005" izz="0.0054" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="meshes/base.stl"/></geometry></visual>
  </link>
  <link name="upper_arm">
    <inertial><origin xyz="0.15 0 0"/><mass value="1.0"/><inertia ixx="0.0004" iyy="0.0077" izz="0.0077" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="meshes/upper_arm.stl"/></geometry></visual>
  </link>
  <link name="forearm">
    <visual><geometry><mesh filename="meshes/forearm.stl"/></geometry></visual>
  </link>
  <link name="hand">
    <inertial><origin xyz="0.025 0 0"/><mass value="0.3"/><inertia ixx="0.00018" iyy="0.00015" izz="0.00015" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="meshes/hand.stl"/></geometry></visual>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/><child link="upper_arm"/><origin xyz="0 0 0.125"/><axis xyz="0 -1 0"/>
    <limit lower="-1.5" upper="1.5" effort="50" velocity="2"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/><child link="forearm"/><origin xyz="0.3 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2" upper="2" effort="20" velocity="2"/>
  </joint>
  <joint name="wrist" type="fixed">
    <parent link="forearm"/><child link="hand"/><origin xyz="0.3 0 0"/>
  </joint>
</robot>
