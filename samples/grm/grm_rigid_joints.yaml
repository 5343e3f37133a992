# The generic robotic mechanism (GRM) of Grazioso, Di Gironimo and Siciliano, "Mechanics-based virtual
# prototyping of robots with deformable bodies and flexible joints": six rigid bodies, a four-bar loop on
# the ground (points 0-1-2'-3') and a branch (through 2, 3, 4, 5) that carries a soft tip 5-6-7-8.
# Variant 1 of 3: rigid joints. See README.md for the topology and the drawing.
title: "GRM, rigid joints"
rigid_bodies:
  # m = 0.15 kg and J = 1e-4 kg m^2 for every body; each at the centroid of the joints it carries.
  - {name: crank, mass: 0.15, inertia: [1.0e-4, 1.0e-4, 1.0e-4], position: [0.1, 0.3, 0]}          # 0-1
  - {name: coupler, mass: 0.15, inertia: [1.0e-4, 1.0e-4, 1.0e-4], position: [0.4, 0.866667, 0]}   # 1-2'-2
  - {name: rocker, mass: 0.15, inertia: [1.0e-4, 1.0e-4, 1.0e-4], position: [1.1, 0.5, 0]}         # 2'-3'
  - {name: guide, mass: 0.15, inertia: [1.0e-4, 1.0e-4, 1.0e-4], position: [0.1, 1.25, 0]}         # 2-3
  - {name: slider, mass: 0.15, inertia: [1.0e-4, 1.0e-4, 1.0e-4], position: [0.35, 1.4, 0.1]}      # 3-4
  - {name: wrist, mass: 0.15, inertia: [1.0e-4, 1.0e-4, 1.0e-4], position: [0.65, 1.45, 0.2]}      # 4-5
beams:
  # The soft tip 5-6-7-8 as three soft bodies joined rigidly at 6 and 7. Section mass
  # diag(0.1, 0.1, 0.1 kg/m, 0.5, 0.5, 0.5 kg m), stiffness diag(1e6, 1e6, 1e6 N, 1, 1, 1 N m^2).
  - name: tip_a
    start: [0.8, 1.6, 0.2]
    end: [1.0, 1.8, 0.3]
    elements: 4
    section: &soft
      {EA: 1.0e6, GA2: 1.0e6, GA3: 1.0e6, GJ: 1.0, EI2: 1.0, EI3: 1.0, mass_per_length: 0.1,
       rotary_inertia: [0.5, 0.5, 0.5]}
  - name: tip_b
    start: tip_a.end
    end: [1.2, 2.0, 0.4]
    elements: 4
    section: *soft
  - name: tip_c
    start: tip_b.end
    end: [1.4, 2.2, 0.5]
    elements: 4
    section: *soft
joints:
  # Actuated: 0, 2, 3, 5 (bang-bang point-to-point in 1 s); passive: 1, 2', 3', 4.
  - {name: j0, type: revolute, a: ground, b: crank, position: [0, 0, 0],
     motion: {type: bang_bang, from: 0, to: 0.5235987755982988, start: 0, end: 1}}        # pi/6
  - {name: j1, type: revolute, a: crank, b: coupler, position: [0.2, 0.6, 0]}
  - {name: j2p, type: revolute, a: coupler, b: rocker, position: [1.0, 1.0, 0]}
  - {name: j3p, type: revolute, a: ground, b: rocker, position: [1.2, 0, 0]}
  - {name: j2, type: revolute, a: coupler, b: guide, position: [0, 1, 0],
     motion: {type: bang_bang, from: 0, to: 0.5235987755982988, start: 0, end: 1}}        # pi/6
  - {name: j3, type: prismatic, a: guide, b: slider, position: [0.2, 1.5, 0], axis: [0.3713906763541037, 0.9284766908852594, 0],
     motion: {type: bang_bang, from: 0, to: 0.75, start: 0, end: 1}}                       # along 2 -> 3
  - {name: j4, type: revolute, a: slider, b: wrist, position: [0.5, 1.3, 0.2]}
  - {name: j5, type: revolute, a: wrist, b: tip_a.start, position: [0.8, 1.6, 0.2], axis: [1, 0, 0],
     motion: {type: bang_bang, from: 0, to: 1.0471975511965976, start: 0, end: 1}}        # pi/3
loads:
  - {type: gravity, value: [0, 0, -9.81]}
  # S-shaped forces at 6, 7 and 8, 0 -> full in 1 s (peak second derivative 400 N/s^2).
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
