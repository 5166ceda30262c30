records:
  - name: decay
    case: decay_case.yaml
    file: good_record.csv
    channels:
      - column: heave
parameters:
  - kind: darg
    group: default
