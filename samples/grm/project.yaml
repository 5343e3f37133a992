# samples/grm/project.yaml: the paper's generic robotic mechanism built from a project file: the six rigid
# bodies come from a CAD file (grm.gltf, made by make_geometry.py) with a marker at every joint, their masses
# and inertias as the paper gives them; the soft tip is written as beams, as in a model file. Resolved, it is
# the same model as grm_flexible_joints.yaml (variant 2: every joint flexible, K = 10), which a test checks.
title: "GRM from a project file (flexible joints, K = 10)"
parameters:
  K: 10               # N m/rad (revolute), N/m (prismatic)
  m: 0.15             # kg, every rigid body
  J: 1.0e-4           # kg m^2
geometry:
  - file: grm.gltf
parts:
  - {select: [crank, coupler, rocker, guide, slider, wrist], role: rigid, mass: "${m}", inertia: ["${J}", "${J}", "${J}"]}
beams:
  # The soft tip 5-6-7-8 as three soft bodies joined rigidly at 6 and 7 (see grm_flexible_joints.yaml).
  - name: tip_a
    start: [0.8, 1.6, 0.2]
    end: [1.0, 1.8, 0.3]
    elements: 4
    section: &soft
      {EA: 1.0e6, GA2: 1.0e6, GA3: 1.0e6, GJ: 1.0, EI2: 1.0, EI3: 1.0, mass_per_length: 0.1,
       rotary_inertia: [0.5, 0.5, 0.5]}
  - {name: tip_b, start: tip_a.end, end: [1.2, 2.0, 0.4], elements: 4, section: *soft}
  - {name: tip_c, start: tip_b.end, end: [1.4, 2.2, 0.5], elements: 4, section: *soft}
joints:
  # Actuated: 0, 2, 3, 5 (bang-bang point-to-point in 1 s, series elastic); passive: 1, 2', 3', 4.
  - {name: j0, type: revolute, stiffness: "${K}", a: ground, b: crank, marker: J0,
     motion: {type: bang_bang, from: 0, to: 0.5235987755982988, start: 0, end: 1}}
  - {name: j1, type: revolute, stiffness: "${K}", a: crank, b: coupler, marker: J1}
  - {name: j2p, type: revolute, stiffness: "${K}", a: coupler, b: rocker, marker: J2p}
  - {name: j3p, type: revolute, stiffness: "${K}", a: ground, b: rocker, marker: J3p}
  - {name: j2, type: revolute, stiffness: "${K}", a: coupler, b: guide, marker: J2,
     motion: {type: bang_bang, from: 0, to: 0.5235987755982988, start: 0, end: 1}}
  - {name: j3, type: prismatic, stiffness: "${K}", a: guide, b: slider, marker: J3,
     motion: {type: bang_bang, from: 0, to: 0.75, start: 0, end: 1}}
  - {name: j4, type: revolute, stiffness: "${K}", a: slider, b: wrist, marker: J4}
  - {name: j5, type: revolute, stiffness: "${K}", a: wrist, b: tip_a.start, marker: J5,
     motion: {type: bang_bang, from: 0, to: 1.0471975511965976, start: 0, end: 1}}
loads:
  - {type: gravity, value: [0, 0, -9.81]}
  - {type: force, point: tip_a.end, value: [100, -100, 0], profile: {type: bang_bang, start: 0, end: 1}}
  - {type: force, point: tip_b.end, value: [-100, 100, 0], profile: {type: bang_bang, start: 0, end: 1}}
  - {type: force, point: tip_c.end, value: [100, -100, 0], profile: {type: bang_bang, start: 0, end: 1}}
analysis:
  type: dynamic
  duration: 1.0
  step: 0.001
  output_interval: 0.01
  rho_inf: 0.8
outputs:
  points: [tip_c.end, wrist]
