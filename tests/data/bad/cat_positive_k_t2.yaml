kind: motor
family: cat_positive_k_t2
