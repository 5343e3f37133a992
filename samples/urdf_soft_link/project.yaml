# samples/urdf_soft_link/project.yaml: a URDF robot arm with one link made soft. The URDF's joints are taken
# as they are (origins, axes, types); the project only says that the forearm is soft polyurethane, makes the
# elbow a flexible joint and drives the shoulder. Rigid links take their URDF inertials. Starting from the
# static sag under gravity, the shoulder lifts the arm by 0.6 rad; the soft forearm and the hand swing.
title: URDF arm with a soft forearm
parameters:
  lift: 0.6            # rad, shoulder motion
geometry:
  - file: arm.urdf     # made by make_geometry.py with its meshes
materials:
  polyurethane: {E: 20e6, nu: 0.45, density: 1150}
parts:
  - {select: base_link, role: ground}
  - {select: [upper_arm, hand], role: rigid}      # URDF inertials
  - {select: forearm, role: soft, material: polyurethane, stations: 16}
joints:
  - name: shoulder
    motion: {type: smooth, start: 0.2, end: 1.2, to: "${lift}"}
  - name: elbow
    stiffness: 15      # N m/rad
    damping: 0.2       # N m s/rad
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
  points: [hand, forearm.end]
