kind: motor
family: cat_empty_file
