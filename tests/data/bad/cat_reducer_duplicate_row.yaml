kind: reducer
family: cat_reducer_duplicate_row
