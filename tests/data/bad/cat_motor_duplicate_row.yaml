kind: motor
family: cat_motor_duplicate_row
