kind: reducer
family: cat_reducer_efficiency_above_one
