# The WEC-Sim sphere (r = 5 m, half immersed, 50 m depth) in a regular wave
# of 1 rad/s, free in heave only, by the potential method with its
# Capytaine database (data/bem_formats/; docs/bem_formats.md). The same run
# with the sphere's WAMIT and NEMOH runs: sphere_wamit.yaml, sphere_nemoh.yaml.
name: WEC-Sim sphere, regular wave, Capytaine database
method: potential
environment:
  water_depth: 50.0                    # m, as the BEM runs
  water_density: 1000.0                # kg/m^3, as the BEM runs
  gravity: 9.81                        # m/s^2, as the BEM runs
platform:
  mass: 261800.0                       # kg: rho (2/3) pi r^3, floating freely
  cog: [0.0, 0.0, -2.0]                # m: the runs' rotation centre
  radii_of_gyration: [3.0, 3.0, 3.0]   # m (only heave is free)
  restrained: [surge, sway, roll, pitch, yaw]
members:
  # the buoyancy at rest only (hydrostatics: database takes the restoring
  # from the database): a stepped sphere, each slice a cylinder of the
  # sphere's volume between its ends; the top one has the sphere's
  # waterplane (D = 10 m)
  - {name: slice_1, end_a: [0, 0, -5.0], end_b: [0, 0, -4.0], diameter: 4.3205, cd: 0.0}
  - {name: slice_2, end_a: [0, 0, -4.0], end_b: [0, 0, -3.0], diameter: 7.1181, cd: 0.0}
  - {name: slice_3, end_a: [0, 0, -3.0], end_b: [0, 0, -2.0], diameter: 8.6410, cd: 0.0}
  - {name: slice_4, end_a: [0, 0, -2.0], end_b: [0, 0, -1.0], diameter: 9.5219, cd: 0.0}
  - {name: slice_5, end_a: [0, 0, -1.0], end_b: [0, 0, -0.2], diameter: 9.9170, cd: 0.0}
  - {name: top, end_a: [0, 0, -0.2], end_b: [0, 0, 5.0], diameter: 10.0, cd: 0.0}
potential:
  database: ../../data/bem_formats/wecsim_sphere/capytaine/sphere_hydrodynamics.nc
  reference_point: [0.0, 0.0, -2.0]    # m: the runs' rotation centre
  hydrostatics: database
waves:
  type: regular
  height: 0.2                          # m
  period: 6.283185307                  # s: 1 rad/s
simulation:
  duration: 200.0                      # s
  time_step: 0.05                      # s
  ramp_time: 40.0                      # s
