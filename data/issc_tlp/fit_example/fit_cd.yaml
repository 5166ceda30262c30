# Worked example 1: one drag coefficient. The columns' C_d from the surge,
# pitch and tendon tension of record.csv (made with C_d = 1.0), started at 0.5.
name: ISSC TLP, columns' C_d from a regular-wave record
records:
  - name: regular
    case: truth.yaml
    file: record.csv
    window: [40.0, 120.0]       # s: after the ramp's transient
    channels:
      - column: surge
      - column: pitch
      - column: tendon_t1_tension
parameters:
  - kind: drag
    group: columns
    start: 0.5
    upper: 3.0
