kind: motor
family: cat_incomplete_motor
