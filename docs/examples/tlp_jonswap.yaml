# The ISSC TLP in a JONSWAP sea, Hs = 8 m, Tp = 12 s, gamma = 3.3, waves
# travelling to 30 deg, no current. 200 s keeps the example short.
base: ../../data/issc_tlp/issc_tlp_platform.yaml
name: ISSC TLP, JONSWAP Hs 8 m Tp 12 s gamma 3.3, heading 30 deg
waves:
  type: irregular
  spectrum: jonswap
  hs: 8.0                   # m
  tp: 12.0                  # s
  gamma: 3.3
  n_components: 100         # band width 0.0183 rad/s: repeats after 343 s
  seed: 7
  heading_deg: 30.0         # direction the waves travel to, from x
simulation:
  duration: 200.0
  time_step: 0.05
  output_step: 0.1
  ramp_time: 20.0
  probes: [[100.0, 0.0]]    # an extra wave-elevation channel at x = 100 m
