kind: motor
family: cat_row_too_many_cells
