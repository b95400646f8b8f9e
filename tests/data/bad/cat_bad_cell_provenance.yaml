kind: motor
family: cat_bad_cell_provenance
