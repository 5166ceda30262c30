records:
  - name: decay
    case: decay_case.yaml
    file: good_record.csv
    channels:
      - column: heave
parameters:
  - kind: tau_max
    start: 30.0
