# Joint fit of both shipped runs: the five coefficients of fit_3061_1.yaml
# (heave and roll A_inf scales, linear heave and roll damping, quadratic
# roll damping) fitted to run 3061_1 (T = 1.158 s, near both resonances)
# and run 3101_3 (T = 0.897 s, above them) together, each run simulated in
# its own measured sea (section_3061_1.yaml, section_3101_3.yaml: probe
# WP_1). One run has one period and one amplitude, so the linear and the
# quadratic roll damping trade against each other (docs/flume.md, section
# 4); a second period and amplitude of the response is what could tell
# them apart. The channels are the two heave accelerometers of each run
# (on the probes' clock; the camera lags in 3061_1 and drifts and reads
# about 12 % low in 3101_3, docs/flume.md sections 3 and 5), with the
# positions, signs and zeros of fit_3061_1.yaml.
name: NTNU 2D section, runs 3061_1 and 3101_3, heave and roll hydrodynamics
records:
  - name: r3061_1
    case: section_3061_1.yaml
    file: upstream/data/3061_1.csv.xz
    time_column: Time
    # as fit_3061_1.yaml: the motion starts at about 22 s; from about 31 s
    # the sea of WP_1 holds the model's own reflection
    window: [22.0, 31.0]
    channels:
      # vertical in the body frame, zeroed on the calm water before the
      # wavemaker starts (about 14 s); sides and signs as fit_3061_1.yaml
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
  - name: r3101_3
    case: section_3101_3.yaml
    file: upstream/data/3101_3.csv.xz
    time_column: Time
    # the window of predict_3101_3.yaml: the motion starts at about 22 s
    # (the wavemaker at about 12 s); from about 28 s WP_1 also holds the
    # model's reflection, and the case's sea (and simulation) ends at 29 s.
    # 7 s, about 8 periods, the first of them the wavemaker's ramp.
    window: [22.0, 29.0]
    channels:
      # the same sensors; the calm water before this run's wavemaker
      # starts (about 12 s) zeroes them
      - column: ACC_Heave_SB
        quantity: accelerometer
        position: [0.0, -0.12995, -0.094]  # m: starboard side
        axis: [0, 0, 1]
        offset: {calm: [0.0, 10.0]}
      - column: ACC_HEAVE_PS
        quantity: accelerometer
        position: [0.0, 0.12995, -0.094]   # m: port side
        axis: [0, 0, 1]
        offset: {calm: [0.0, 10.0]}
# Every parameter applies to both records (no `records:` key): one set of
# coefficients for both periods. Starts and bounds as fit_3061_1.yaml.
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
  # weight auto (the default): each of the four channels weighted by its
  # own noise, estimated from its residuals, so that the smaller 3101_3
  # response (its starboard side's amplitude 0.4 of 3061_1's) counts by how
  # well the model fits it, not by its size. Converges in 39 iterations
  # over 4 noise passes, with the linear roll damping held on its bound 0
  # (docs/flume.md section 6)
  max_iterations: 80
