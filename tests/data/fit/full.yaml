# A fit file with every kind of parameter and every residual, for
# tests/fit_reader_test.cc. Paths are relative to this directory.
name: ISSC TLP, drag and damping
records:
  - name: regular
    case: ../../../data/issc_tlp/regular_current.yaml
    file: tiny_record.csv
    time_column: t
    window: [10, 300.5]
    channels:
      - column: surge
      - column: pitch
        weight: 2.5
      - column: tension_1
        quantity: tendon_t1_tension
        weight: auto
  - name: decay
    case: ../../../data/issc_tlp/regular_current.yaml
    file: ./tiny_record.csv
    residual: spectrum
    bands: [[0.2, 0.5], [0.5, 1.2]]
    log: false
    channels:
      - column: surge
  - name: stats
    case: ../../../data/issc_tlp/regular_current.yaml
    file: tiny_record.csv
    residual: statistics
    statistics: [std, max]
    channels:
      - column: heave_measured
        quantity: heave
parameters:
  - kind: drag
    group: columns
    start: 0.6
    upper: 2.0
    prior: {mean: 0.7, std: 0.2}
  - kind: drag
    group: pontoons
    direction: z
    start: 1.0
    lower: 0.1
    upper: 3
    scale: 0.5
  - kind: added_mass
    group: columns
    direction: y
    start: 1.0
  - kind: linear_damping
    dofs: [heave, pitch]
    start: -1.0e5
  - kind: quadratic_damping
    name: bq_surge
    dofs: [surge, surge]
    start: 1.0e6
    lower: 0
  - kind: current_speed
    start: 0.9
    records: [regular, stats]
  - kind: current_direction_deg
    start: 10
    lower: -30
    upper: 30
    prior: {mean: 0, std: 5}
    scale: 15
  - kind: tau_max
    start: 30
  - kind: added_mass_scale
    start: 1
  - kind: added_mass_scale
    dof: heave
    start: 1.1
  - kind: initial_displacement
    dof: pitch
    start: 0.5
    lower: -2
    upper: 2
  - kind: initial_displacement
    dof: surge
    start: 3.0
  - kind: time_shift
    records: [decay]
    start: 0.1
    lower: -1
    upper: 1
solver:
  max_iterations: 20
  derivatives: numeric
  loss: huber
  loss_scale: 2
