kind: motor
family: cat_missing_name_column
