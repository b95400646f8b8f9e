kind: motor
family: cat_unknown_unit
