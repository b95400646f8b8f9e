kind: motor
family: cat_not_utf8
