# Steel cantilever, 1 m x 10 mm x 10 mm, 40 elements: its first natural frequencies about the reference state.
# Euler-Bernoulli clamped-free beam (Blevins, Formulas for Natural Frequency and Mode Shape, 1979, table 8-1):
#   f_n = (beta_n L)^2 / (2 pi L^2) sqrt(EI / mu),  beta_n L = 1.8751, 4.6941, 7.8548,
# EI = E h^4 / 12 = 175 N m^2, mu = rho h^2 = 0.785 kg/m: f = 8.3557, 52.365, 146.62 Hz, each twice (bending in
# y and in z: the section is square). The beam's discretisation (lumped mass, constant strain per element) and the
# section's shear and rotary inertia (Timoshenko) lower them by 1e-4 to 1e-3 (docs/validation.md).
title: "Steel cantilever: bending modes"
materials:
  steel: {E: 2.1e11, nu: 0.3, density: 7850}
beams:
  - name: bar
    start: [0, 0, 0]
    end: [1, 0, 0]
    elements: 40
    section:
      material: steel
      shape: {type: rectangle, width: 0.01, height: 0.01}
supports:
  - {point: bar.start, type: clamp}
analysis:
  type: modal
  modes: 6
outputs:
  points: [bar.end]
