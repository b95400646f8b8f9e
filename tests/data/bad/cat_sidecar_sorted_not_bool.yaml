kind: motor
family: cat_sidecar_sorted_not_bool
sorted: sometimes
