kind: motors
