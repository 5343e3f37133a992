# samples/soft_finger/project.yaml: a pneumatic bending actuator clamped at its base and inflated.
# `rodforge run project.yaml -o out` imports finger.stl (made by make_geometry.py), turns the silicone bar
# into a beam with its sections (the air chamber becomes a hole in each), takes the chamber's area and
# offset from those holes, applies the pressure as a follower bending actuation, and tabulates the tip.
title: Soft pneumatic finger
parameters:
  pressure: 60e3          # Pa, final chamber pressure
  stations: 21
geometry:
  - file: finger.stl
    unit: mm
materials:
  silicone: {E: 0.6e6, nu: 0.49, density: 1070}   # a Dragon Skin-like elastomer
parts:
  - select: "*"
    name: finger
    role: soft
    material: silicone
    stations: ${stations}
    start_near: [0, 0, 0]  # the base face: finger.start is the clamped end, finger.end the tip
supports:
  - {part: finger, end: start, type: clamp}
loads:
  - type: bending_actuation
    part: finger
    pressure: ${pressure}  # chamber area and lever arm from the sections' cavity
analysis:
  type: static
  load_steps: 10
outputs:
  points: [finger.end]
