kind: motor
family: cat_empty_name
