# The paper's regular-wave case: H = 5 m, T = 7 s, uniform current 0.91 m/s
# along the waves (Morison method).
base: issc_tlp_platform.yaml
name: ISSC TLP, regular 5 m 7 s, current 0.91 m/s
waves:
  type: regular
  height: 5.0
  period: 7.0
  heading_deg: 0.0
  stretching: wheeler
current:
  speed: 0.91
  direction_deg: 0.0
  profile: uniform
simulation:
  duration: 400.0
  time_step: 0.05
  output_step: 0.1
  ramp_time: 20.0
