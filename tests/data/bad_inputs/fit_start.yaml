records:
  - name: decay
    case: decay_case.yaml
    file: good_record.csv
    channels:
      - column: heave
parameters:
  - kind: drag
    group: default
    start: 5.0
    upper: 3.0
