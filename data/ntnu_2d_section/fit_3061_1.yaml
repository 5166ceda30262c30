# Fit of the section's heave and roll added mass (A_inf scales) and damping
# (linear heave and roll, quadratic roll) to run 3061_1, with the sea of
# probe WP_1 (section_3061_1.yaml). The fitted channels are the two heave
# accelerometers on the hull's inner sides, 0.12995 m either side of the
# centreline: they share the data-acquisition clock of the probes, while
# the camera motions (Heave, Roll, Sway) lag by about two seconds in this
# run, and in 3101_3 drift and read about 12 % low (docs/flume.md). Their mean is the heave
# acceleration, their difference the roll acceleration.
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
      # vertical in the body frame, zeroed on the calm water before the
      # wavemaker starts (about 14 s). Which side each is on and its sign
      # were read from the record: with the unfitted model, SB at y < 0
      # and both reading upwards give R^2 0.988 (PS 0.82) (hydrofit compare
      # of this file, docs/flume.md).
      - column: ACC_Heave_SB
        quantity: accelerometer
        position: [0.0, -0.12995, -0.094]  # m: starboard side, at the CG's height
        axis: [0, 0, 1]
        offset: {calm: [0.0, 10.0]}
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
  # the linear roll damping goes to its bound 0; the solver holds it there
  # (from iteration 7 in the first noise pass) and converges in 46
  # iterations over 4 noise passes (weight auto: each accelerometer weighted
  # by its noise; docs/flume.md, docs/fit_reference.md)
  max_iterations: 80
