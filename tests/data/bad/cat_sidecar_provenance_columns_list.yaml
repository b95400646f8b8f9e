kind: motor
provenance:
  columns: [R_ohm, datasheet]
