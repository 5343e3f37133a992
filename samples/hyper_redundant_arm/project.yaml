# samples/hyper_redundant_arm/project.yaml: a hyper-redundant arm of rigid links with elastic joints carrying
# a flexible payload (the remote maintenance case of Grazioso et al.). The joints are found where the links
# touch (contact: true) with their axis given; the first one is a series elastic actuator that lifts the arm
# by 0.3 rad in 1.5 s, starting from the static equilibrium under gravity. Look at the joint angles in
# out/tables/joints.csv, the hose tip in out/tables/points.csv, and out/animation.glb.
title: Hyper-redundant arm with a flexible payload
parameters:
  k_joint: 400        # N m/rad, each elastic joint
  c_joint: 2          # N m s/rad
  lift: 0.3           # rad, commanded at the first joint
  hose_density: 1100  # kg/m^3, the payload's: its mass
geometry:
  - file: arm.obj     # made by make_geometry.py
materials:
  aluminium: {E: 70e9, nu: 0.33, density: 2700}
  rubber: {E: 5e6, nu: 0.45, density: "${hose_density}"}
parts:
  - {select: base, role: ground}
  - {select: "link*", role: rigid, material: aluminium}
  - {select: hose, role: soft, material: rubber, stations: 21, start_near: [0.6, 0, 0]}
joints:
  - name: j1
    type: revolute
    a: base
    b: link1
    contact: true
    axis: [0, -1, 0]                  # positive angles lift the arm
    stiffness: ${k_joint}
    damping: ${c_joint}
    motion: {type: smooth, start: 0, end: 1.5, to: "${lift}"}
  - {name: j2, type: revolute, a: link1, b: link2, contact: true, axis: [0, -1, 0], stiffness: "${k_joint}", damping: "${c_joint}"}
  - {name: j3, type: revolute, a: link2, b: link3, contact: true, axis: [0, -1, 0], stiffness: "${k_joint}", damping: "${c_joint}"}
  - {name: j4, type: revolute, a: link3, b: link4, contact: true, axis: [0, -1, 0], stiffness: "${k_joint}", damping: "${c_joint}"}
  - {name: j5, type: revolute, a: link4, b: link5, contact: true, axis: [0, -1, 0], stiffness: "${k_joint}", damping: "${c_joint}"}
  - {name: j6, type: revolute, a: link5, b: link6, contact: true, axis: [0, -1, 0], stiffness: "${k_joint}", damping: "${c_joint}"}
  - {name: grip, type: fixed, a: link6, b: hose, contact: true}
loads:
  - {type: gravity, value: [0, 0, -9.81]}
analysis:
  type: dynamic
  duration: 2.5
  step: 0.005
  output_interval: 0.02
  rho_inf: 0.7
  initial_state: static
outputs:
  points: [hose.end, link6]
