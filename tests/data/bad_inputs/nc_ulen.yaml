base: cylinder.yaml
method: potential
potential:
  database: no_such_run.nc
  ulen: 2.0
