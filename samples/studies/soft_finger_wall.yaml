# samples/studies/soft_finger_wall.yaml: the soft finger of samples/soft_finger with its wall thickness as a
# parameter, for soft_finger_study.yaml. The geometry is finger_wall_${wall}.stl (make_geometry.py writes one
# per wall thickness the study varies); everything else is the sample finger's.
title: Soft pneumatic finger, walls of ${wall} mm
parameters:
  wall: 2                 # mm, side and top walls of the air chamber (a finger_wall_W.stl each)
  pressure: 60e3          # Pa, final chamber pressure
  stations: 21
geometry:
  - file: finger_wall_${wall}.stl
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
