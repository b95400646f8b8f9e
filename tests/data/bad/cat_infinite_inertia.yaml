kind: motor
family: cat_infinite_inertia
