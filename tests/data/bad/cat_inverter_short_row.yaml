kind: inverter
family: cat_inverter_short_row
switching_frequency_Hz: 5000
