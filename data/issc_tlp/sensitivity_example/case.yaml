# The shipped regular-wave case (ISSC TLP, H = 5 m, T = 7 s, current
# 0.91 m/s, Morison method) shortened to 60 s, so that the sensitivity
# example runs in seconds. The 20 s ramp is kept; the statistics of
# params.yaml use the 30 s after it.
base: ../regular_current.yaml
name: ISSC TLP, regular 5 m 7 s, current 0.91 m/s (sensitivity example, 60 s)
simulation:
  duration: 60.0
  time_step: 0.05
  output_step: 0.1
  ramp_time: 20.0
