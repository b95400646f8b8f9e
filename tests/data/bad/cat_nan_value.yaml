kind: motor
family: cat_nan_value
