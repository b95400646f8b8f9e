kind: motor
family: cat_non_numeric_word
