kind: motor
family: cat_negative_mass
