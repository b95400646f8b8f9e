kind: reducer
family: cat_reducer_efficiency_zero
