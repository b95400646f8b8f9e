kind: motor
family: cat_duplicate_column
