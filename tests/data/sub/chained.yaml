# Two levels of bases, the first in the parent directory.
base: ../derived_irregular.yaml
name: chained
simulation:
  time_step: 0.1
