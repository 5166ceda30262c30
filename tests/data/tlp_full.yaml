# A tension-leg platform after Chitrapu & Ertekin (1995), exercising most
# options of the case format. Used by tests/case_io_test.cc: the test checks
# values by line, so keep the layout when editing.
name: paper_tlp
method: morison
environment:
  water_depth: 300
  water_density: 1025
  gravity: 9.81
platform:
  name: TLP
  mass: 4.0e7
  cog: [0, 0, -5.5]
  radii_of_gyration: [35.1, 35.1, 40.2]
members:
  - name: column_1
    group: columns
    end_a: [-30, -30, -35]
    end_b: [-30, -30, 20]
    diameter: 17
    cd: 0.6
    ca: 1.0
    end_ca: 0.5
    end_cd: 0.2
    end_loads: [true, false]
    element_length: 2.5
  - name: column_2
    group: columns
    end_a: [30, -30, -35]
    end_b: [30, -30, 20]
    diameter: 17
  - name: pontoon_south
    group: pontoons
    end_a: [-30, -30, -30]
    end_b: [30, -30, -30]
    section: rectangular
    width: 8
    height: 10
    up: [0, 0.2, 1]
    cd: [2.0, 1.5]
    ca: [1.0, 0.8]
    end_loads: false
    elements: 12
tendons:
  - name: tendon_1
    fairlead: [-30, -30, -35]
    anchor: [-30, -30, -300]
    pretension: auto
    ea: 6.0e9
  - name: tendon_2
    fairlead: [30, -30, -35]
    anchor: [30, -30, -300]
    pretension: auto
    stiffness: 2.2e7
waves:
  type: irregular
  heading_deg: 30
  stretching: extrapolation
  spectrum: jonswap
  hs: 11.4
  tp: 15
  gamma: 2.5
  n_components: 300
  omega_min: 0.2
  omega_max: 1.6
  seed: 42
current:
  speed: 0.5
  direction_deg: 45
  profile: power_law
  exponent: 0.142857
restoring:
  linear_damping:
    - [1.0e5, 0, 0, 0, 0, 0]
    - [0, 1.0e5, 0, 0, 0, 0]
    - [0, 0, 2.0e5, 0, 0, 0]
    - [0, 0, 0, 3.0e8, 0, 0]
    - [0, 0, 0, 0, 3.0e8, 0]
    - [0, 0, 0, 0, 0, 1.0e8]
  constant_force: [1.0e5, 0, 0, 0, -2.0e6, 0]
simulation:
  duration: 1000
  time_step: 0.05
  output_step: 0.25
  ramp_time: 50
  initial_displacement: {surge: 2, pitch_deg: 1.5}
  initial_velocity: {heave: 0.1, yaw_deg: 2}
  probes: [[0, 0], [50, -10]]
  max_translation: 150
  max_angle_deg: 30
