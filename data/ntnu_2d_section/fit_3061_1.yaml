# Fit of the section's heave and roll added mass (A_inf scales) and damping
# (linear heave and roll, quadratic roll) to the camera-measured motions of
# run 3061_1, with the sea of probe WP_1 (section_3061_1.yaml), and a time
# shift of the camera record (the data set's known timing error).
name: NTNU 2D section, run 3061_1, heave and roll hydrodynamics
records:
  - name: r3061_1
    case: section_3061_1.yaml
    file: upstream/data/3061_1.csv.xz
    time_column: Time
    # The motion starts at about 22 s; from about 31 s the sea of WP_1 holds
    # the model's own reflection (section_3061_1.yaml), and the beach and
    # wavemaker reflections reach the model by about 35 s.
    window: [22.0, 31.0]
    channels:
      - column: Heave
        quantity: heave
      - column: Roll            # [rad] in the file
        quantity: roll
      - column: Sway
        quantity: sway
parameters:
  - kind: added_mass_scale
    dof: heave
    start: 1.0
    lower: 0.3
    upper: 3.0
  - kind: added_mass_scale
    dof: roll
    start: 1.0
    lower: 0.3
    upper: 3.0
  - kind: linear_damping
    dofs: [heave, heave]
    start: 8.7                  # N s/m: the rig's dry sway damping, "similar in heave"
  - kind: linear_damping
    dofs: [roll, roll]
    start: 0.1                  # N m s: about 1 % of critical
  - kind: quadratic_damping
    dofs: [roll, roll]
    start: 0.2                  # N m s^2
  - kind: time_shift
    records: [r3061_1]
    # s: hydrofit compares the record at t with the simulation at t + shift
    # (src/fit/fit.cc), so a camera record that lags the motion by d has
    # shift -d. Start: the camera's lag behind the accelerometers, 0.82 s
    # (cross-correlation of Heave with the heave accelerometers,
    # flume_example.sh; ambiguous modulo the wave period 1.158 s).
    start: -0.82
    lower: -1.3
    upper: -0.3
