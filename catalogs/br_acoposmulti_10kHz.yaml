kind: inverter
family: br_acoposmulti_10kHz
manufacturer: B&R
series: ACOPOSmulti 8BVI
switching_frequency_Hz: 10000
source: "Meoni & Carricato (2018), Table 10, after B&R ACOPOSmulti user's manual [31]"
description: >
  Loss coefficients of Eq. 12 at f_s = 10kHz; rated and peak currents. Masses not published.
provenance:
  default: "paper:Table 10"
