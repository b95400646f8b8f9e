kind: inverter
family: cat_inverter_negative_current
