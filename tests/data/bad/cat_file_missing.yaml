kind: motor
family: cat_file_missing
