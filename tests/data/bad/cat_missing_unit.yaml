kind: motor
family: cat_missing_unit
