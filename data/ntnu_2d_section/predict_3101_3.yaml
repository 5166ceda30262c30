# The prediction of run 3101_3 (T = 0.897 s) against its record, for
# `hydrofit compare` (docs/compare.md, docs/flume.md): the camera motions
# Heave, Roll and Sway over 22-29 s (the response starts at about 22 s; from
# about 28 s WP_1, the sea of section_3101_3.yaml, also holds the model's
# reflection), with the parameters of fit_3061_1.yaml except its time_shift
# (a property of run 3061_1's camera clock, not of this run). Their starts
# are the unfitted values; `hydrofit compare ... --values out/flume/fit/fit.json`
# replaces them by name with the values fitted to run 3061_1.
name: NTNU 2D section, run 3101_3 predicted with the 3061_1 coefficients
records:
  - name: r3101_3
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
