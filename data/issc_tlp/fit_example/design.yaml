# Design example: before booking the tank. The worked example's run (the
# 5 m, 7 s regular wave with 0.91 m/s current, surge and pitch compared over
# 40-120 s) is planned but not yet made, so the record has no file. What
# would it determine of the columns' C_d and the current speed, with noise
# of 5 % of each channel's std? And which one extra run would help most?
# The starts are what the design assumes the truth is (truth.yaml's values).
# Run: hydrofit design data/issc_tlp/fit_example/design.yaml --out DIR
name: ISSC TLP, which runs to book for C_d of the columns and the current
records:
  - name: regular
    case: truth.yaml
    window: [40.0, 120.0]       # s: after the ramp's transient
    channels:
      - column: surge
      - column: pitch
parameters:
  - kind: drag
    group: columns
    start: 1.0
  - kind: current_speed
    start: 0.91
design:
  noise: 0.05                   # noise std: 5 % of each channel's std in its window
  candidates:
    - name: T10                 # the same height, 10 s period
      case: design_t10.yaml
      window: [40.0, 120.0]
      channels:
        - column: surge
        - column: pitch
    - name: T5                  # the same height, 5 s period
      case: design_t5.yaml
      window: [40.0, 120.0]
      channels:
        - column: surge
        - column: pitch
    - name: repeat              # the planned run once more
      case: truth.yaml
      window: [40.0, 120.0]
      channels:
        - column: surge
        - column: pitch
    - name: tension             # the planned run with a load cell on tendon 1
      case: truth.yaml
      window: [40.0, 120.0]
      channels:
        - column: tendon_t1_tension
