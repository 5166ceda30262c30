# Sea states from a table (docs/batch.md): each row of batch_table.csv is a
# sea state with its current, and each row runs with two seeds (vary beside
# a table: every row with every combination), 6 runs.
name: ISSC TLP, three sea states from a table, two seeds each
case: bretschneider_current.yaml
table: batch_table.csv
vary:
  waves.seed: [1, 2]
statistics:
  - tendon_t1_tension.max
  - surge.mean
  - surge.max
statistics_from: ramp
