# Worked example: how the TLP's response to the regular wave and current of
# case.yaml depends on the columns' C_d and C_a and on the current speed.
# Nominal values: the case's (C_d = C_a = 1, U = 0.91 m/s).
name: ISSC TLP regular wave, columns' coefficients and current
sweep:
  range: [0.5, 1.5]   # factors on the nominal value
  points: 5
parameters:
  - kind: drag
    group: columns
  - kind: added_mass
    group: columns
  - kind: current_speed
statistics:
  - channel: surge
    statistic: mean
    window: [30, 60]
  - channel: surge
    statistic: std
    window: [30, 60]
  - channel: pitch
    statistic: sda
    window: [30, 60]
  - channel: tendon_t1_tension
    statistic: range
    window: [30, 60]
  - channel: pitch
    statistic: peak_period
    window: [30, 60]
