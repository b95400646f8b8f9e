kind: motor
family: cat_missing_required_column
