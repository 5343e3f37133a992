# samples/continuum_robot/project.yaml: a soft continuum robot of two consecutive bending segments (the
# catheter case of Grazioso et al.). Each segment is bent by its own tendon pair, modelled as an active
# bending moment inside that segment: first the proximal half bends in the x-z plane, then the distal half
# bends sideways, so the tip leaves the plane. Dynamic, from rest; the tip trajectory is in
# out/tables/points.csv and out/plots/.
title: Two-segment continuum robot
parameters:
  EI: 6.0e-4              # N m^2, about what the tube's section and material give (see out/model/parts/)
  bend1: 1.5708           # rad, proximal segment's bend (a quarter turn)
  bend2: 1.0472           # rad, distal segment's bend
  length: 0.3
geometry:
  - file: catheter.stl    # made by make_geometry.py
materials:
  pebax: {E: 20e6, nu: 0.4, density: 1100}
parts:
  - {select: "*", name: tube, role: soft, material: pebax, stations: 31, start_near: [0, 0, 0]}
supports:
  - {part: tube, end: start, type: clamp}
loads:
  # moment = EI * bend / (segment length), about world axes at the reference state
  - type: bending_actuation
    part: tube
    from: 0
    to: 0.5
    moment: [0, "${-EI * bend1 / (length / 2)}", 0]
    profile: {type: smooth, start: 0, end: 1}
  - type: bending_actuation
    part: tube
    from: 0.5
    to: 1
    moment: [0, 0, "${EI * bend2 / (length / 2)}"]
    profile: {type: smooth, start: 1, end: 2}
analysis:
  type: dynamic
  duration: 3
  step: 0.005
  output_interval: 0.05
  rho_inf: 0.6
outputs:
  points: [tube.end, tube.15]
