kind: reducer
family: lenze_gfl06
manufacturer: Lenze
series: GFL06, 2-stage parallel-axis gearboxes
source: "Meoni & Carricato (2018), Table 8, after Lenze L-force gearboxes catalog [30]"
description: >
  Ratio and input inertia per Table 8; efficiency 0.96 in both directions from the table
  caption. Mass is not published (the paper says it does not vary with ratio for this series).
provenance:
  default: "paper:Table 8"
