name: bad_base
environment:
  water_depth: 300
  water_density: -1025
platform:
  mass: 4.0e7
  cog: [0, 0, -5]
  radii_of_gyration: [35, 35, 40]
members:
  - name: column
    end_a: [0, 0, -35]
    end_b: [0, 0, 20]
    diameter: 17
simulation:
  duration: 600
  time_step: 0.05
