records:
  - name: decay
    case: decay_case.yaml
    file: good_record.csv
    channels:
      - column: roll
parameters:
  - kind: drag
    group: default
    start: 1.0
