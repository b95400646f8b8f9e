kind: motor
family: cat_sidecar_provenance_misspelled_key
provenance:
  defualt: datasheet
