base: cylinder.yaml
method: potential
potential:
  database: no_such_database
  taper_fraction: 0
