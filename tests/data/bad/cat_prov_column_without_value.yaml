kind: motor
family: cat_prov_column_without_value
