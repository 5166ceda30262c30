# The prediction of run 3101_3 (T = 0.897 s) against its record, for
# `hydrofit compare` (docs/compare.md, docs/flume.md), over 22-29 s (the
# response starts at about 22 s; from about 28 s WP_1, the sea of
# section_3101_3.yaml, also holds the model's reflection), with the
# parameters of fit_3061_1.yaml. Their starts are the unfitted values;
# `hydrofit compare ... --values out/flume/fit/fit.json` replaces them by
# name with the values fitted to run 3061_1. Two records of the same run:
# the heave accelerometers (the channels of the fit, on the probes' clock),
# and the camera motions, whose clock and gain are uncertain (docs/flume.md),
# so that the lag search of compare treats each on its own.
name: NTNU 2D section, run 3101_3 predicted with the 3061_1 coefficients
records:
  - name: r3101_3
    case: section_3101_3.yaml
    file: upstream/data/3101_3.csv.xz
    time_column: Time
    window: [22.0, 29.0]
    channels:
      - column: ACC_Heave_SB
        quantity: accelerometer
        position: [0.0, -0.12995, -0.094]  # m (fit_3061_1.yaml says why)
        offset: {calm: [0.0, 10.0]}
      - column: ACC_HEAVE_PS
        quantity: accelerometer
        position: [0.0, 0.12995, -0.094]
        offset: {calm: [0.0, 10.0]}
  - name: r3101_3_camera
    case: section_3101_3.yaml
    file: upstream/data/3101_3.csv.xz
    time_column: Time
    window: [22.0, 29.0]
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
