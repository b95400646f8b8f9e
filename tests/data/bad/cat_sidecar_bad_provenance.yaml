kind: motor
family: cat_sidecar_bad_provenance
provenance:
  default: guessed
