kind: motor
family: cat_sidecar_unknown_completion_rule
completion: [phase_u4]
