records:
  - name: decay
    case: decay_case.yaml
    file: good_record.csv
    channels:
      - {column: heave, weight: -1}
parameters:
  - kind: drag
    group: default
    start: 1.0
