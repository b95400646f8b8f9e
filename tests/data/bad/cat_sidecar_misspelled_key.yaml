kind: motor
family: cat_sidecar_misspelled_key
manufacterer: ACME
