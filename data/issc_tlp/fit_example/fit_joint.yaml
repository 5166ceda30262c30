# Worked example 2: several parameters jointly. C_d of the columns and of
# the pontoons and the current speed from the same record, each started
# 50 % off (truth: 1.0, 1.0, 0.91 m/s).
name: ISSC TLP, drag coefficients and current from a regular-wave record
records:
  - name: regular
    case: truth.yaml
    file: record.csv
    window: [40.0, 120.0]
    channels:
      - column: surge
      - column: heave
      - column: pitch
      - column: tendon_t1_tension
parameters:
  - kind: drag
    group: columns
    start: 1.5
    upper: 3.0
  - kind: drag
    group: pontoons
    start: 0.5
    upper: 3.0
  - kind: current_speed
    start: 0.455
    upper: 2.0
