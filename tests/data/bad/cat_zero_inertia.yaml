kind: motor
family: cat_zero_inertia
