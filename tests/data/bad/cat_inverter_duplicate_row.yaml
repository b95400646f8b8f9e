kind: inverter
family: cat_inverter_duplicate_row
switching_frequency_Hz: 5000
