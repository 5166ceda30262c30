base: cylinder.yaml
method: potential
potential:
  database: no_such_database
  tau_max: 30
  kernel_extent: 20
