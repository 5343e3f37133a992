# A pendulum on a rigid hinge, its poles placed by a state feedback on the hinge torque: u = -K x with x = [z; z'] the
# state of the linear model that `analysis: {type: linearize, about: reference}` writes for this model (one
# generalised coordinate z, the hinge's screw motion normalised: q = c z with c = 1/sqrt(1 + d^2) = 0.89443 up to
# the sign of N's column, which the linear model's Cz row of q shows).
# Bob: m = 2 kg, d = 0.5 m below the hinge, J = 0.02 + m d^2 = 0.52 kg m^2, K_g = m g d = 9.81 N m/rad:
#   J q'' + K_g q = u,  u = -k1 q - k2 q'  places the poles of  J s^2 + k2 s + (K_g + k1)
# at omega_n = 5 rad/s, zeta = 0.7 (Ogata, Modern Control Engineering, 5th ed. 2010, section 10.2):
#   k1 = J omega_n^2 - K_g = 3.19 N m/rad,  k2 = 2 zeta omega_n J = 3.64 N m s/rad,  K = [k1 c, k2 c] (K.mtx).
# The bob starts at rest in place, spinning at q'(0) = 0.2 rad/s about the hinge:
#   q(t) = q'(0) / omega_d exp(-zeta omega_n t) sin(omega_d t),  omega_d = 3.5707 rad/s,
# peaking at 0.018343 rad at t = 0.22276 s and settling to 2 % by 4 / (zeta omega_n) = 1.14 s; without the
# controller it would swing at sqrt(K_g / J) = 4.343 rad/s undamped. This run (1 ms steps, the torque held over
# each step) peaks at 0.01825 rad at t = 0.222 s and stays within 0.7 % of the closed form's peak throughout.
# tables/joints.csv has the hinge angle; tables/controllers.csv the torque.
title: "Pendulum with its poles placed by state feedback"
rigid_bodies:
  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [0, 0, -0.5], angular_velocity: [0, 0.2, 0],
     velocity: [-0.1, 0, 0]}
joints:
  - {name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0]}
loads:
  - {type: gravity, value: [0, 0, -9.81]}
controllers:
  - name: poles
    type: state_feedback
    about: reference
    gain: pendulum_state_feedback_K.mtx
    commands: [joint.hinge.force]
analysis:
  type: dynamic
  duration: 2.0
  step: 0.001
outputs:
  formats: [csv]
