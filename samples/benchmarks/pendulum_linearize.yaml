# A rigid pendulum on a sprung, damped hinge, hanging under gravity: its linear state-space model about the static
# equilibrium, from the hinge torque and the gravity multiplier to the bob's position and the hinge angle and rate.
# Bob: m = 2 kg, its centre d = 0.5 m below the hinge, J_c = 0.02 kg m^2 about the hinge axis y, so
# J = J_c + m d^2 = 0.52 kg m^2; spring k = 3 N m/rad, damper c = 0.2 N m s/rad. One degree of freedom:
#   J q'' + c q' + (k + m g d) q = tau,  omega_n^2 = (k + m g d) / J = 24.635 rad^2/s^2,
#   zeta = c / (2 J omega_n) = 0.038745, eigenvalues of A: -zeta omega_n +- i omega_n sqrt(1 - zeta^2)
#   = -0.19231 +- 4.9596 i 1/s (Rao, Mechanical Vibrations, 5th ed. 2011, section 2.6: viscously damped free
#   vibration), and the static gain of q from tau 1 / (k + m g d) = 0.078064 rad/(N m).
title: "Rigid pendulum on a flexible hinge: linear model"
rigid_bodies:
  - {name: bob, mass: 2.0, inertia: [0.01, 0.02, 0.03], position: [0, 0, -0.5]}
joints:
  - {name: hinge, type: revolute, a: ground, b: bob, position: [0, 0, 0], axis: [0, 1, 0], stiffness: 3.0,
     damping: 0.2}
loads:
  - {type: gravity, value: [0, 0, -9.81]}
analysis:
  type: linearize
  about: static
  inputs:
    - {joint: hinge}
    - {load: 0}
  outputs:
    - {point: bob, quantity: position}
    - {joint: hinge, quantity: q}
    - {joint: hinge, quantity: q_dot}
outputs:
  formats: [csv]
