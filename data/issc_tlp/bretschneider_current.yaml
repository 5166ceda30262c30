# The paper's irregular sea: Bretschneider Hs = 11.4 m, Tp = 15 s, with the
# uniform current 0.91 m/s (Morison method).
base: issc_tlp_platform.yaml
name: ISSC TLP, Bretschneider Hs 11.4 m Tp 15 s, current 0.91 m/s
waves:
  type: irregular
  spectrum: bretschneider
  hs: 11.4
  tp: 15.0
  n_components: 150         # band width 0.0098 rad/s: no repeat within 600 s
  seed: 1
  heading_deg: 0.0
  stretching: wheeler
current:
  speed: 0.91
  direction_deg: 0.0
simulation:
  duration: 600.0
  time_step: 0.05
  output_step: 0.1
  ramp_time: 30.0
