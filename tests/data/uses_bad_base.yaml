base: bad_base.yaml
name: uses_bad_base
