# Run 3101_3 (scenario B, wave period index 10: T = 0.897 s, H1 = 0.024 m):
# the section of section.yaml in the measured sea of probe WP_1 (4.00 m
# up-wave of the model, y = -4.0), with the base's (unfitted) coefficients.
# predict_3101_3.yaml runs it with the values fitted to run 3061_1
# (hydrofit compare --values). The window starts at t = 0 in calm water (the wavemaker starts
# at about 12 s), so simulation time = record time. It ends at 29 s: from
# about 28 s WP_1 also sees the waves reflected by the model.
base: section.yaml
name: NTNU 2D section, run 3101_3 (T 0.897 s, H 0.024 m), measured sea at WP_1
waves:
  type: measured
  record: upstream/data/3101_3.csv.xz
  time_column: Time
  column: WP_1
  probe: [0.0, -4.0]
  heading_deg: 90.0           # waves travel +y
  window: [0.0, 29.0]
  omega_max: 12.0             # rad/s: the wave (7.0 rad/s); its 2nd harmonic
                              # (14 rad/s) lies past the BEM's 10.47 rad/s
  check_column: WP_2          # 2.05 m up-wave of the model
  check_probe: [0.0, -2.05]
simulation:
  duration: 29.0
  ramp_time: 12.0             # damps the window's wrap-around at the start
