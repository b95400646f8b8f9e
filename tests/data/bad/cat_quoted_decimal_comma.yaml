kind: motor
