kind: motor
family: cat_good_motors
