records:
  - name: decay
    case: decay_case.yaml
    file: no_such_record.csv
    channels:
      - column: heave
parameters:
  - kind: drag
    group: default
    start: 1.0
