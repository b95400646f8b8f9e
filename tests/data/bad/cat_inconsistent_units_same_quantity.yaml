kind: motor
family: cat_inconsistent_units_same_quantity
