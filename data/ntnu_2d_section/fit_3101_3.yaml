# Fit of the five coefficients of fit_3061_1.yaml to run 3101_3 alone
# (T = 0.897 s, above the heave and roll resonances): the control for the
# joint fit of both runs (fit_joint.yaml, docs/flume.md), which tells what
# this run on its own wants. The channels are the two heave accelerometers
# (the camera lags and reads about 12 % low in this run, docs/flume.md),
# with the positions, signs and zeros of fit_3061_1.yaml.
name: NTNU 2D section, run 3101_3, heave and roll hydrodynamics
records:
  - name: r3101_3
    case: section_3101_3.yaml
    file: upstream/data/3101_3.csv.xz
    time_column: Time
    # the window of predict_3101_3.yaml: the motion starts at about 22 s;
    # from about 28 s WP_1 also holds the model's reflection, and the
    # case's sea (and simulation) ends at 29 s
    window: [22.0, 29.0]
    channels:
      - column: ACC_Heave_SB
        quantity: accelerometer
        position: [0.0, -0.12995, -0.094]  # m: starboard side (fit_3061_1.yaml says why)
        axis: [0, 0, 1]
        offset: {calm: [0.0, 10.0]}       # s: before the wavemaker starts (about 12 s)
      - column: ACC_HEAVE_PS
        quantity: accelerometer
        position: [0.0, 0.12995, -0.094]   # m: port side
        axis: [0, 0, 1]
        offset: {calm: [0.0, 10.0]}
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
solver:
  # both roll damping terms go to their bound 0 (docs/flume.md)
  max_iterations: 80
