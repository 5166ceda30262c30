# Run 3061_1 (scenario B, wave period index 6: T = 1.158 s, H1 = 0.024 m):
# the section of section.yaml in the measured sea of probe WP_1.
# WP_1 stands 4.00 m up-wave of the model (3.00 m from the wavemaker; the
# model at 7.00 m), so at y = -4.0. The window starts at the record's t = 0,
# in calm water (the wavemaker starts at about 14 s), so simulation time =
# record time. It ends at 31 s: from about 30 s WP_1 also sees the waves
# reflected by the model (they reach it from about 26 s and grow over the
# 5-period ramp), which a measured incident sea must not contain.
base: section.yaml
name: NTNU 2D section, run 3061_1 (T 1.158 s, H 0.024 m), measured sea at WP_1
waves:
  type: measured
  record: upstream/data/3061_1.csv.xz
  time_column: Time
  column: WP_1
  probe: [0.0, -4.0]
  heading_deg: 90.0           # waves travel +y, from the wavemaker to the beach
  window: [0.0, 31.0]
  omega_max: 12.0             # rad/s: the wave and its 2nd harmonic (10.9); above
                              # is probe noise, and the BEM ends at 10.47 rad/s
  check_column: WP_2          # 2.05 m up-wave of the model
  check_probe: [0.0, -2.05]
simulation:
  duration: 31.0              # the window's length (the sea repeats after it)
  ramp_time: 12.0             # damps the window's periodic wrap-around at the
                              # start; the real waves reach the model at ~21 s
