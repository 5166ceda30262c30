# The case the worked example's reference record is made from: the shipped
# regular-wave case (C_d = 1.0 on columns and pontoons, current 0.91 m/s),
# 120 s, sampled every 0.5 s.
base: ../regular_current.yaml
name: ISSC TLP, regular 5 m 7 s, current 0.91 m/s (fit example truth)
simulation:
  duration: 120.0
  time_step: 0.05
  output_step: 0.5
  ramp_time: 20.0
