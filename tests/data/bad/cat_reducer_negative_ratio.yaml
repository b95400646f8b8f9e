kind: reducer
family: cat_reducer_negative_ratio
