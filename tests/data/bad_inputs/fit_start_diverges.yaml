records:
  - name: decay
    case: decay_case.yaml
    file: good_record.csv
    channels:
      - column: heave
parameters:
  - kind: linear_damping
    dofs: [heave, heave]
    start: -1e9
    lower: -1e10
