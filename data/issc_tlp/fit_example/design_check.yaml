# The check of the design example (design.yaml): the planned run, made as
# planned (design_record.csv, by make_design_record.sh: noise 5 % of each
# channel's std over 40-120 s), fitted for the two parameters the design
# looked at, each started 50 % off (truth: C_d 1.0, current 0.91 m/s). The
# fit's standard errors should come out near the design's predicted ones.
name: ISSC TLP, the design example's planned run, made and fitted
records:
  - name: regular
    case: truth.yaml
    file: design_record.csv
    window: [40.0, 120.0]
    channels:
      - column: surge
      - column: pitch
parameters:
  - kind: drag
    group: columns
    start: 0.5
    upper: 3.0
  - kind: current_speed
    start: 0.455
    upper: 2.0
