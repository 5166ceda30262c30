base: cylinder.yaml
method: potential
potential:
  database: no_such_database
  hydrostatics: database
  excitation: scattering
