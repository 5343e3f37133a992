# samples/studies/pendulum_joint_study.yaml: a study whose base is a model file rather than a project. Its
# designs change the model's numbers by path: the shoulder joint's torsion spring and the rod's bending
# stiffness. How far does the released rod swing past the vertical, how hard does the joint hold it, and
# does the energy balance close? `rodforge study pendulum_joint_study.yaml -o out/pendulum` runs the 9
# designs (docs/studies.md).
title: Soft rod on a flexible joint, joint spring x rod bending stiffness
base: ../dynamics/flexible_pendulum_joint.yaml
set:
  analysis.duration: 1.5               # s: the first swing down and back
designs:
  grid:
    joints.shoulder.stiffness: [0.25, 1, 4]           # N m/rad
    beams.rod.section.EI2: {from: 1.25, to: 20, count: 3, log: true}  # N m^2: 1.25, 5 and 20
criteria:
  - name: swing                        # rad, the joint's largest angle from the horizontal release
    joint: shoulder
    quantity: q
    of: max_abs
    max: 1.5
  - name: tip_drop                     # m, the rod end's lowest point below the joint
    point: rod.end
    quantity: uz
    of: min
  - name: joint_force                  # N, the largest force the joint carries
    joint: shoulder
    quantity: force
    of: max
  - name: spring_to_rod                # the spring's stiffness against the rod's bending stiffness over its length
    expression: joints.shoulder.stiffness / (beams.rod.section.EI2 / 1.0)
  - name: energy_error                 # the energy balance's drift, relative to the largest energy
    quantity: energy_error
    of: final
    max: 0.01
