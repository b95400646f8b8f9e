kind: motor
family: cat_equal_size_index
