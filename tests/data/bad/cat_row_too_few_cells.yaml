kind: motor
family: cat_row_too_few_cells
