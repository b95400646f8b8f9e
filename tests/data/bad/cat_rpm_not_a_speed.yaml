kind: motor
family: cat_rpm_not_a_speed
