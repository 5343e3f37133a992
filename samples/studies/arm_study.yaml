# samples/studies/arm_study.yaml: how stiff must the hyper-redundant arm's elastic joints be for its first
# joint to follow the commanded lift, and what torque does its actuator need, as the payload (the flexible
# hose, through its density) gets heavier? `rodforge study arm_study.yaml -o out/arm_study` runs the 9
# designs (docs/studies.md).
title: Hyper-redundant arm, joint stiffness x payload
base: ../hyper_redundant_arm/project.yaml
designs:
  grid:
    k_joint: {from: 200, to: 800, count: 3, log: true}  # N m/rad: 200, 400, 800
    hose_density: {from: 1100, to: 17600, count: 3, log: true}  # kg/m^3: the payload 1, 4 and 16 times as heavy
criteria:
  - name: j1_final           # rad, the first joint's angle at the end of the lift
    joint: j1
    quantity: q
    of: final
  - name: tracking_error     # rad, how far it is from the commanded lift
    expression: abs(j1_final - lift)
    max: 0.03
  - name: j1_torque          # N m, the largest torque the first joint's actuator applies
    joint: j1
    quantity: drive_force
    of: max_abs
    max: 10
  - name: hose_tip_speed     # m/s, how hard the payload swings
    point: hose.end
    quantity: speed
    of: max
  - name: energy_error       # the energy balance's drift, relative to the largest energy
    quantity: energy_error
    of: final
    max: 0.01
