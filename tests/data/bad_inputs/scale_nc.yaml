base: cylinder.yaml
method: potential
environment:
  water_density: 1000.0
potential:
  database: no_such_run.nc
