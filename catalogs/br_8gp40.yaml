kind: reducer
family: br_8gp40
manufacturer: B&R
series: 8GP40 size 60, 1-stage planetary (incl. flipped, beta < 1)
source: "Meoni & Carricato (2018), Table 9, after B&R standard planetary gearboxes [33]"
description: >
  Rows marked (flipped) are the same gearboxes mounted the other way round (Sec. 3.1,
  footnote 6): beta = 1/ratio, and the inertia printed in Table 9 for them is already
  reflected to the motor side. Efficiency 0.96 both ways, from the caption.
provenance:
  default: "paper:Table 9"
