# a case whose keys are indented, and a stray comma below them
  name: an indented case
 ,# the comma
