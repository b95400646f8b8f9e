kind: motor
motor_type: AC induction
