kind: reducer
family: cat_reducer_short_row
