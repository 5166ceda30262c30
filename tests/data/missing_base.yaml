name: missing_base
base: no_such_base.yaml
