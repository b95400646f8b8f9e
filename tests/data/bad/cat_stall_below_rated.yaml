kind: motor
family: cat_stall_below_rated
