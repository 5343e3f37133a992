# samples/studies/soft_finger_study.yaml: which walls and pressures bend the soft finger far enough without
# straining the silicone too much? `rodforge study soft_finger_study.yaml -o out/finger_study` runs the 12
# designs and writes out/finger_study/results.csv and junit.xml (docs/studies.md).
title: Soft finger, wall thickness x pressure
base: soft_finger_wall.yaml
designs:
  grid:
    wall: [1.5, 2, 2.5]                         # mm
    pressure: {from: 20e3, to: 80e3, count: 4}  # Pa
criteria:
  - name: tip_angle          # rad, the tip section's rotation from rest
    point: finger.end
    quantity: rotation_angle
    of: final
    min: 0.4
  - name: tip_drop           # m, how far the tip moves down
    point: finger.end
    quantity: uz
    of: min
  - name: peak_strain        # the largest axial strain along the finger, at any load step
    beam: finger
    quantity: axial_strain
    of: max_abs
    max: 0.04
  - name: wall_strain        # the largest tensile strain in the silicone: its outermost fibre, at any load step
    beam: finger
    quantity: fibre_strain_max
    of: max
    max: 0.12
  - name: peak_curvature     # 1/m
    beam: finger
    quantity: curvature_z
    of: max_abs
  - name: converged
    quantity: converged
    of: final
    min: 1
  - name: bending_per_strain # how much bending each unit of strain buys
    expression: tip_angle / peak_strain
    min: 12
timeout: 120
