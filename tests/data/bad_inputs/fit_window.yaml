records:
  - name: decay
    case: decay_case.yaml
    file: good_record.csv
    window: [100.0, 200.0]
    channels:
      - column: heave
parameters:
  - kind: drag
    group: default
    start: 1.0
