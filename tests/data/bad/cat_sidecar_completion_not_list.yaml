kind: motor
family: cat_sidecar_completion_not_list
completion: phase_u3
