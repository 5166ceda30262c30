# Design example, with correlated noise: design.yaml's plan and candidates,
# but the noise of neighbouring samples (0.5 s apart) correlated by 0.8, as
# from an instrument sampled faster than its noise bandwidth or a filtered
# signal. Each sample then tells less: the predicted errors grow, most for
# what the slow part of the response carries, and the ranking can change.
# Run: hydrofit design data/issc_tlp/fit_example/design_ar1.yaml --out DIR
name: ISSC TLP, which runs to book, with AR(1) noise of correlation 0.8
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
  noise_correlation: 0.8        # AR(1): neighbouring samples' noise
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
