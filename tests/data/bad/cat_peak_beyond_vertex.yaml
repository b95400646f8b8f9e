kind: motor
family: cat_peak_beyond_vertex
