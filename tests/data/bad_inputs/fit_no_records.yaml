records: []
parameters:
  - kind: drag
    group: default
    start: 1.0
