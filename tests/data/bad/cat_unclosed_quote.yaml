kind: motor
family: cat_unclosed_quote
