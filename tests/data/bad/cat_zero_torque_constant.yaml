kind: motor
family: cat_zero_torque_constant
