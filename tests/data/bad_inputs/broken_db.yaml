base: cylinder.yaml
method: potential
potential:
  database: broken
