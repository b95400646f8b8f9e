kind: motor
family: [unclosed
source: x
