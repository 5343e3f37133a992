# A rigid pendulum swung to 0.6 rad and held there by a PID controller on its hinge torque, as a digital controller
# would: sampled every 2 ms (the torque held between samples), seeing the angle through an encoder of 0.5 mrad
# resolution with 1 ms of delay, its torque limited to +-8 N m with the integral clamped while it is saturated.
# The swing between t = 0.1 and 0.35 s saturates it for about 0.13 s; it overshoots by 2.5 % and settles to the
# encoder's resolution.
# Bob: m = 2 kg, its centre d = 0.5 m below the hinge, J = 0.02 + m d^2 = 0.52 kg m^2 about the hinge axis y; the
# torque that holds it at q is m g d sin q (5.54 N m at 0.6 rad), which the integral term supplies.
# tables/controllers.csv has the target, the measurement as the controller saw it, the error, the torque and
# whether it was saturated, per step; tables/joints.csv the hinge's angle.
title: "Pendulum held by a PID controller"
rigid_bodies:
  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [0, 0, -0.5]}
joints:
  - {name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0]}
loads:
  - {type: gravity, value: [0, 0, -9.81]}
controllers:
  - name: hold_angle
    measure: {joint: hinge}
    target: {type: smooth, start: 0.1, end: 0.35, from: 0, to: 0.6}
    command: joint.hinge.force
    kp: 60
    ki: 120
    kd: 8
    derivative_filter: 0.004
    derivative_on: measurement
    limits: [-8, 8]
    anti_windup: clamp
    sample_period: 0.002
    sensor: {delay: 0.001, quantization: 0.0005}
analysis:
  type: dynamic
  duration: 2.0
  step: 0.001
outputs:
  formats: [csv, report]
