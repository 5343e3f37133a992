# The generic robotic mechanism (GRM, samples/grm/: Grazioso, Di Gironimo and Siciliano, "Mechanics-based virtual
# prototyping of robots with deformable bodies and flexible joints") with its four actuated joints torque
# controlled: PID controllers on joint.J.force track the paper's point-to-point motions (bang-bang, 1 s) as their
# targets, sampled every 5 ms with the torque held between samples. The joints are those of
# grm_flexible_damped_joints.yaml (K = 10, D = 5 at every joint, so a torque acts alongside the joint's spring and
# damper); the tip forces are left out, gravity stays (the integral terms hold the tip up).
# Each loop is designed on the inertia J its torque meets at rest, 1 / (C_z M_r^-1 C_z^T)_jj from the linear model
# (rodforge linearize, input joint.J.force, output J's coordinate): kp = J wn^2, kd = 2 zeta wn J, ki = kp wn / 5
# with wn = 60 rad/s and zeta = 1, the derivative filtered over 20 ms (J0 = 0.0752 kg m^2, J2 = 0.0453 kg m^2,
# J3 = 0.208 kg, J5 = 0.0188 kg m^2). A larger ki (kp wn / 2) tracks better at small amplitude but makes the j2
# loop unstable once the slider is out and the inertia j2 moves has grown.
# The joints follow their motions within 4.1 % (j0), 3.1 % (j2), 0.38 % (j3) and 5.1 % (j5) of the motion's
# amplitude, within 0.8 % at the end.
# tables/controllers.csv has each joint's target, angle, error and torque per step; tables/joints.csv the joints.
# tests/validation/grm_control_validation_test.cpp checks it against the exact sampled-data response of its
# linear model and its energy balance (docs/validation.md).
title: "GRM, joints tracking their motions by PID torque control"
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
  # Actuated by the controllers: 0, 2, 3, 5; passive: 1, 2', 3', 4.
  - {name: j0, type: revolute, stiffness: 10, damping: 5, a: ground, b: crank, position: [0, 0, 0]}
  - {name: j1, type: revolute, stiffness: 10, damping: 5, a: crank, b: coupler, position: [0.2, 0.6, 0]}
  - {name: j2p, type: revolute, stiffness: 10, damping: 5, a: coupler, b: rocker, position: [1.0, 1.0, 0]}
  - {name: j3p, type: revolute, stiffness: 10, damping: 5, a: ground, b: rocker, position: [1.2, 0, 0]}
  - {name: j2, type: revolute, stiffness: 10, damping: 5, a: coupler, b: guide, position: [0, 1, 0]}
  - {name: j3, type: prismatic, stiffness: 10, damping: 5, a: guide, b: slider, position: [0.2, 1.5, 0], axis: [0.3713906763541037, 0.9284766908852594, 0]}
  - {name: j4, type: revolute, stiffness: 10, damping: 5, a: slider, b: wrist, position: [0.5, 1.3, 0.2]}
  - {name: j5, type: revolute, stiffness: 10, damping: 5, a: wrist, b: tip_a.start, position: [0.8, 1.6, 0.2], axis: [1, 0, 0]}
loads:
  - {type: gravity, value: [0, 0, -9.81]}
controllers:
  - {name: track_j0, measure: {joint: j0}, command: joint.j0.force, kp: 271, ki: 3250, kd: 9.02, derivative_filter: 0.02,
     sample_period: 0.005, target: {type: bang_bang, from: 0, to: 0.5235987755982988, start: 0, end: 1}}   # pi/6
  - {name: track_j2, measure: {joint: j2}, command: joint.j2.force, kp: 163, ki: 1960, kd: 5.43, derivative_filter: 0.02,
     sample_period: 0.005, target: {type: bang_bang, from: 0, to: 0.5235987755982988, start: 0, end: 1}}   # pi/6
  - {name: track_j3, measure: {joint: j3}, command: joint.j3.force, kp: 750, ki: 9000, kd: 25.0, derivative_filter: 0.02,
     sample_period: 0.005, target: {type: bang_bang, from: 0, to: 0.75, start: 0, end: 1}}                 # along 2 -> 3
  - {name: track_j5, measure: {joint: j5}, command: joint.j5.force, kp: 67.5, ki: 810, kd: 2.25, derivative_filter: 0.02,
     sample_period: 0.005, target: {type: bang_bang, from: 0, to: 1.0471975511965976, start: 0, end: 1}}   # pi/3
analysis:
  type: dynamic
  duration: 1.5
  step: 0.001
  output_interval: 0.01
  rho_inf: 0.8
outputs:
  points: [tip_c.end, wrist]
