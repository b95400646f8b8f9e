kind: motor
family: cat_sidecar_provenance_unknown_column
provenance:
  columns:
    R_mohm: datasheet
