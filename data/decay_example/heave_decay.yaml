# Heave free decay of a freely floating vertical cylinder (D = 10 m, draft
# 5 m, the cylinder of docs/examples/floating_cylinder.yaml) in calm water,
# released from rest 1 m above its equilibrium. Its only heave damping is
# the extra linear and quadratic damping below (a vertical cylinder's
# members give no heave drag or added mass: end_cd = end_ca = 0), so a decay
# analysis should recover B1 = 2.0e4 N s/m and B2 = 2.0e4 N s^2/m^2 with
# m = 402516.56 kg and C = rho g pi D^2 / 4 = 789 467 N/m (T_n = 4.49 s).
environment:
  water_depth: 50.0                    # m
platform:
  mass: 402516.56                      # kg: rho pi D^2 / 4 x draft
  cog: [0.0, 0.0, -3.0]                # m
  radii_of_gyration: [3.0, 3.0, 3.5]   # m, about the CG
members:
  - name: hull
    end_a: [0.0, 0.0, -5.0]            # keel
    end_b: [0.0, 0.0, 5.0]             # 5 m freeboard
    diameter: 10.0
restoring:
  linear_damping:                      # N s/m in heave (row 3, column 3)
    - [0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0]
    - [0, 0, 2.0e4, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0]
  quadratic_damping:                   # N s^2/m^2 in heave
    - [0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0]
    - [0, 0, 2.0e4, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0]
    - [0, 0, 0, 0, 0, 0]
simulation:
  duration: 60.0                       # s: 13 periods
  time_step: 0.025                     # s
  output_step: 0.05                    # s
  initial_displacement: {heave: 1.0}   # m
