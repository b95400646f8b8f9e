kind: motor
family: cat_header_only
