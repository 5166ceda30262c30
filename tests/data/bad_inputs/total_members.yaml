base: cylinder.yaml
method: potential
potential:
  database: no_such_database
  excitation: total
