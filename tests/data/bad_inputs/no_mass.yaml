# A freely floating vertical cylinder, D = 10 m, draft 5 m, in calm water,
# with only the required keys (everything else takes its default).
environment:
  water_depth: 50.0                    # m
platform:
  cog: [0.0, 0.0, -3.0]                # m, below the centre of buoyancy at -2.5 m
  radii_of_gyration: [3.0, 3.0, 3.5]   # m, about the CG
members:
  - name: hull
    end_a: [0.0, 0.0, -5.0]            # keel
    end_b: [0.0, 0.0, 5.0]             # 5 m freeboard
    diameter: 10.0
simulation:
  duration: 60.0                       # s
  time_step: 0.05                      # s
