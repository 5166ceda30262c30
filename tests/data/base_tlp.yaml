# Base case for the merge tests: a TLP in regular waves.
name: base_tlp
environment:
  water_depth: 300
  water_density: 1025
platform:
  mass: 4.0e7
  cog: [0, 0, -5]
  radii_of_gyration: [35, 35, 40]
members:
  - name: column
    end_a: [0, 0, -35]
    end_b: [0, 0, 20]
    diameter: 17
    cd: 0.6
tendons:
  - name: tendon
    fairlead: [0, 0, -35]
    anchor: [0, 0, -300]
    pretension: 1.0e7
    ea: 6.0e9
waves:
  type: regular
  heading_deg: 10
  height: 5
  period: 7
current:
  speed: 0.3
simulation:
  duration: 600
  time_step: 0.05
  ramp_time: 20
