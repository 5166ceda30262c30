base: no_such_base.yaml
