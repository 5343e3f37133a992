# samples/parallel_platform/project.yaml: a 3-RPS parallel mechanism whose elastic prismatic legs carry a
# rigid steel payload (the remote handling case of Grazioso et al.). Every joint is placed on a marker of the
# CAD file (platform.gltf, empty nodes R1..S3): hinges at the leg feet, series elastic slides in the legs,
# ball joints under the payload. The slides start from the static sag under the payload's weight, then leg 1
# extends by 30 mm and leg 2 retracts by 20 mm, tilting the payload.
title: 3-RPS platform with series elastic legs
parameters:
  k_leg: 2.0e4        # N/m, each leg's spring
  c_leg: 150          # N s/m
geometry:
  - file: platform.gltf   # made by make_geometry.py
materials:
  aluminium: {E: 70e9, nu: 0.33, density: 2700}
  steel: {E: 210e9, nu: 0.3, density: 7850}
parts:
  - {select: base, role: ground}
  - {select: "leg*", role: rigid, material: aluminium}
  - {select: payload, role: rigid, material: steel}
joints:
  - {name: hinge1, type: revolute, a: base, b: leg1_lower, marker: R1}
  - {name: hinge2, type: revolute, a: base, b: leg2_lower, marker: R2}
  - {name: hinge3, type: revolute, a: base, b: leg3_lower, marker: R3}
  - name: slide1
    type: prismatic
    a: leg1_lower
    b: leg1_upper
    marker: P1
    stiffness: ${k_leg}
    damping: ${c_leg}
    motion: {type: smooth, start: 0.2, end: 1.0, to: 0.03}
  - name: slide2
    type: prismatic
    a: leg2_lower
    b: leg2_upper
    marker: P2
    stiffness: ${k_leg}
    damping: ${c_leg}
    motion: {type: smooth, start: 0.2, end: 1.0, to: -0.02}
  - {name: slide3, type: prismatic, a: leg3_lower, b: leg3_upper, marker: P3, stiffness: "${k_leg}", damping: "${c_leg}"}
  - {name: ball1, type: spherical, a: leg1_upper, b: payload, marker: S1}
  - {name: ball2, type: spherical, a: leg2_upper, b: payload, marker: S2}
  - {name: ball3, type: spherical, a: leg3_upper, b: payload, marker: S3}
loads:
  - {type: gravity, value: [0, 0, -9.81]}
analysis:
  type: dynamic
  duration: 2
  step: 0.002
  output_interval: 0.01
  rho_inf: 0.7
  initial_state: static
outputs:
  points: [payload]
