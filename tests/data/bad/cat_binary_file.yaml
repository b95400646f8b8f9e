kind: motor
family: cat_binary_file
