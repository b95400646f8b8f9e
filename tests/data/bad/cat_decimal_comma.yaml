kind: motor
family: cat_decimal_comma
