# A batch of fits (docs/batch.md): the worked example's C_d (fit_cd.yaml)
# fitted over three windows of the record, to see how far the estimate
# depends on the part of the record compared. A list value is quoted, so
# that it reaches the fit file as the YAML text it is.
name: C_d over three windows of the record
fit: fit_cd.yaml
vary:
  records.0.window: ["[40.0, 120.0]", "[40.0, 80.0]", "[80.0, 120.0]"]
statistics: [cd.columns.value, cd.columns.std_error, fit.cost]
