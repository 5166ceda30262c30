# ISSC tension-leg platform (Teigen 1983), the seed paper's reference platform:
# geometry, mass and tendons shared by the load cases in this folder (each case
# names this file as its `base`). Particulars and which of them are assumed:
# README.md in this folder. Coordinates: origin on the still-water level at
# the platform centre, z up, x along wave heading 0.
name: ISSC TLP
method: morison
environment:
  water_depth: 450.0        # m
  water_density: 1025.0     # kg/m^3
  gravity: 9.80665          # m/s^2
platform:
  name: ISSC TLP
  mass: 40.5e6              # kg (assumed, README.md)
  cog: [0.0, 0.0, 3.0]      # m, KG = 38 m
  radii_of_gyration: [38.76, 38.76, 42.42]   # m about the CG
members:
  - name: column_1
    group: columns
    end_a: [43.125, 43.125, -35.0]    # keel
    end_b: [43.125, 43.125, 20.0]     # above the highest crest of the shipped seas
    diameter: 16.88
    cd: 1.0
    ca: 1.0
    element_length: 2.5
    end_loads: [true, false]
  - name: column_2
    group: columns
    end_a: [-43.125, 43.125, -35.0]    # keel
    end_b: [-43.125, 43.125, 20.0]     # above the highest crest of the shipped seas
    diameter: 16.88
    cd: 1.0
    ca: 1.0
    element_length: 2.5
    end_loads: [true, false]
  - name: column_3
    group: columns
    end_a: [-43.125, -43.125, -35.0]    # keel
    end_b: [-43.125, -43.125, 20.0]     # above the highest crest of the shipped seas
    diameter: 16.88
    cd: 1.0
    ca: 1.0
    element_length: 2.5
    end_loads: [true, false]
  - name: column_4
    group: columns
    end_a: [43.125, -43.125, -35.0]    # keel
    end_b: [43.125, -43.125, 20.0]     # above the highest crest of the shipped seas
    diameter: 16.88
    cd: 1.0
    ca: 1.0
    element_length: 2.5
    end_loads: [true, false]
  - name: pontoon_1
    group: pontoons
    section: rectangular
    end_a: [43.125, -34.685, -29.75]
    end_b: [43.125, 34.685, -29.75]
    width: 7.5                  # m, horizontal
    height: 10.5                # m, vertical
    cd: [1.0, 1.0]              # [horizontal, vertical]
    ca: [1.0, 1.0]
    element_length: 3.5
  - name: pontoon_2
    group: pontoons
    section: rectangular
    end_a: [34.685, 43.125, -29.75]
    end_b: [-34.685, 43.125, -29.75]
    width: 7.5                  # m, horizontal
    height: 10.5                # m, vertical
    cd: [1.0, 1.0]              # [horizontal, vertical]
    ca: [1.0, 1.0]
    element_length: 3.5
  - name: pontoon_3
    group: pontoons
    section: rectangular
    end_a: [-43.125, 34.685, -29.75]
    end_b: [-43.125, -34.685, -29.75]
    width: 7.5                  # m, horizontal
    height: 10.5                # m, vertical
    cd: [1.0, 1.0]              # [horizontal, vertical]
    ca: [1.0, 1.0]
    element_length: 3.5
  - name: pontoon_4
    group: pontoons
    section: rectangular
    end_a: [-34.685, -43.125, -29.75]
    end_b: [34.685, -43.125, -29.75]
    width: 7.5                  # m, horizontal
    height: 10.5                # m, vertical
    cd: [1.0, 1.0]              # [horizontal, vertical]
    ca: [1.0, 1.0]
    element_length: 3.5
tendons:
  - name: t1
    fairlead: [43.125, 43.125, -35.0]
    anchor: [43.125, 43.125, -450.0]
    pretension: auto          # shares (buoyancy - weight) at rest: about 3.43e7 N each
    stiffness: 1.03e8         # N/m, EA/L (assumed, README.md)
  - name: t2
    fairlead: [-43.125, 43.125, -35.0]
    anchor: [-43.125, 43.125, -450.0]
    pretension: auto          # shares (buoyancy - weight) at rest: about 3.43e7 N each
    stiffness: 1.03e8         # N/m, EA/L (assumed, README.md)
  - name: t3
    fairlead: [-43.125, -43.125, -35.0]
    anchor: [-43.125, -43.125, -450.0]
    pretension: auto          # shares (buoyancy - weight) at rest: about 3.43e7 N each
    stiffness: 1.03e8         # N/m, EA/L (assumed, README.md)
  - name: t4
    fairlead: [43.125, -43.125, -35.0]
    anchor: [43.125, -43.125, -450.0]
    pretension: auto          # shares (buoyancy - weight) at rest: about 3.43e7 N each
    stiffness: 1.03e8         # N/m, EA/L (assumed, README.md)
# Run alone, this file is the platform at rest in calm water (it must stay
# there); the load cases override the sea and the simulation.
simulation:
  duration: 200.0
  time_step: 0.05
  output_step: 0.5
