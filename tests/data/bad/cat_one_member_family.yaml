kind: motor
family: cat_one_member_family
