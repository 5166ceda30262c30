# The least a fit file needs; everything else takes its default.
records:
  - name: run
    case: ../../../data/issc_tlp/regular_current.yaml
    file: tiny_record.csv
    channels:
      - column: surge
parameters:
  - kind: drag
    group: columns
    start: 1.0
