kind: motor
family: cat_unsorted_size_index
