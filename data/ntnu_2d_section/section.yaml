# NTNU 2D section (Sundsdal et al. 2025, scenario B): the model free in sway,
# heave and roll on its rig, in the 0.6 m wide, 1.0 m deep NTNU wave flume.
# Shared base of the run cases beside it (each adds its sea and duration).
# Particulars: upstream/docs/experimental_setup.md; choices: README.md here.
# Frame: x along the prism (across the flume), y along the flume = the wave
# direction (waves travel +y, heading 90 deg), z up; origin on the SWL at the
# section centreline, 7 m from the wavemaker (probe 5's position).
name: NTNU 2D section, 3 DOF (sway, heave, roll)
method: potential
environment:
  water_depth: 1.0          # m
  water_density: 1000.0     # kg/m^3, fresh water (as the BEM)
  gravity: 9.80665
platform:
  name: NTNU section
  mass: 46.2208             # kg: the hull's displacement at its 0.20 m draft,
                            # rho x 0.078875 m^2 x 0.586 m (static imbalance 0);
                            # the stated displacement is 46.8 kg (1.2 % more)
  cog: [0.0, 0.0, -0.094]   # m: KG = 0.106 m (measured on the rig), draft 0.20
  radii_of_gyration: [0.144, 0.17, 0.20]  # m: roll 0.36 B; pitch, yaw held (unused)
  restrained: [surge, pitch, yaw]
members:
  # Ten vertical strips of 0.04 m across the beam (chosen when members were
  # slender: a horizontal box was wetted along its axis only, without a
  # waterplane), each from the keel to the deck (z = +0.056, D = 0.256 m),
  # 0.586 m along x. The strips' waterplane gives C33 and the box's waterplane
  # inertia: by their spread 99 % (sum b y_i^2 = 0.00528 against B^3/12 =
  # 0.00533 m^3), by their own width the rest (10 b^3/12 = 0.00005 m^3).
  # Bilges (r = 0.0512 m): the two outer strips' keels are raised 14.06 mm so
  # that the area is the BEM hull's 0.078875 m^2 (2 (1 - pi/4) r^2 less than
  # the box's 0.08 m^2).
  - name: strip_1
    group: hull
    end_a: [0.0, -0.18, -0.1859375]
    end_b: [0.0, -0.18, 0.056]
    section: rectangular
    width: 0.04             # m along y (local z = global x for a vertical member)
    height: 0.586           # m along x: the model's length
    cd: [0.0, 0.0]          # no member drag: viscous damping is fitted
    element_length: 0.05
  - name: strip_2
    group: hull
    end_a: [0.0, -0.14, -0.2]
    end_b: [0.0, -0.14, 0.056]
    section: rectangular
    width: 0.04             # m along y (local z = global x for a vertical member)
    height: 0.586           # m along x: the model's length
    cd: [0.0, 0.0]          # no member drag: viscous damping is fitted
    element_length: 0.05
  - name: strip_3
    group: hull
    end_a: [0.0, -0.10, -0.2]
    end_b: [0.0, -0.10, 0.056]
    section: rectangular
    width: 0.04             # m along y (local z = global x for a vertical member)
    height: 0.586           # m along x: the model's length
    cd: [0.0, 0.0]          # no member drag: viscous damping is fitted
    element_length: 0.05
  - name: strip_4
    group: hull
    end_a: [0.0, -0.06, -0.2]
    end_b: [0.0, -0.06, 0.056]
    section: rectangular
    width: 0.04             # m along y (local z = global x for a vertical member)
    height: 0.586           # m along x: the model's length
    cd: [0.0, 0.0]          # no member drag: viscous damping is fitted
    element_length: 0.05
  - name: strip_5
    group: hull
    end_a: [0.0, -0.02, -0.2]
    end_b: [0.0, -0.02, 0.056]
    section: rectangular
    width: 0.04             # m along y (local z = global x for a vertical member)
    height: 0.586           # m along x: the model's length
    cd: [0.0, 0.0]          # no member drag: viscous damping is fitted
    element_length: 0.05
  - name: strip_6
    group: hull
    end_a: [0.0, 0.02, -0.2]
    end_b: [0.0, 0.02, 0.056]
    section: rectangular
    width: 0.04             # m along y (local z = global x for a vertical member)
    height: 0.586           # m along x: the model's length
    cd: [0.0, 0.0]          # no member drag: viscous damping is fitted
    element_length: 0.05
  - name: strip_7
    group: hull
    end_a: [0.0, 0.06, -0.2]
    end_b: [0.0, 0.06, 0.056]
    section: rectangular
    width: 0.04             # m along y (local z = global x for a vertical member)
    height: 0.586           # m along x: the model's length
    cd: [0.0, 0.0]          # no member drag: viscous damping is fitted
    element_length: 0.05
  - name: strip_8
    group: hull
    end_a: [0.0, 0.10, -0.2]
    end_b: [0.0, 0.10, 0.056]
    section: rectangular
    width: 0.04             # m along y (local z = global x for a vertical member)
    height: 0.586           # m along x: the model's length
    cd: [0.0, 0.0]          # no member drag: viscous damping is fitted
    element_length: 0.05
  - name: strip_9
    group: hull
    end_a: [0.0, 0.14, -0.2]
    end_b: [0.0, 0.14, 0.056]
    section: rectangular
    width: 0.04             # m along y (local z = global x for a vertical member)
    height: 0.586           # m along x: the model's length
    cd: [0.0, 0.0]          # no member drag: viscous damping is fitted
    element_length: 0.05
  - name: strip_10
    group: hull
    end_a: [0.0, 0.18, -0.1859375]
    end_b: [0.0, 0.18, 0.056]
    section: rectangular
    width: 0.04             # m along y (local z = global x for a vertical member)
    height: 0.586           # m along x: the model's length
    cd: [0.0, 0.0]          # no member drag: viscous damping is fitted
    element_length: 0.05
restoring:
  # the two 30 N/m springs, measured 59.4 N/m together (static offset tests);
  # sway is otherwise unrestrained
  stiffness_matrix:
    - [0, 0,    0, 0, 0, 0]
    - [0, 59.4, 0, 0, 0, 0]
    - [0, 0,    0, 0, 0, 0]
    - [0, 0,    0, 0, 0, 0]
    - [0, 0,    0, 0, 0, 0]
    - [0, 0,    0, 0, 0, 0]
  # rig damping from the dry decay tests: 8.70 N s/m in sway, "assumed similar
  # in heave"; roll left to the fit
  linear_damping:
    - [0, 0,   0,   0, 0, 0]
    - [0, 8.7, 0,   0, 0, 0]
    - [0, 0,   8.7, 0, 0, 0]
    - [0, 0,   0,   0, 0, 0]
    - [0, 0,   0,   0, 0, 0]
    - [0, 0,   0,   0, 0, 0]
potential:
  database: upstream/bem/ntnu_section   # HAMS, WAMIT format, per 0.586 m model
  reference_point: [0.0, 0.0, 0.0]      # SWL, section centreline
  tau_max: 10.0                          # s: kernels below 0.3 % of L(0) there (irf)
simulation:
  duration: 30.0
  time_step: 0.02
  output_step: 0.02
