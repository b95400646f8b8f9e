kind: reducer
family: apex_peii_peii090_b19
manufacturer: Apex Dynamics
series: PEII PEII090
description: motor bore 19 mm
source: Apex Dynamics, Planetary Gearbox New Generation P-Series, APEX-2025-06-PII/PIIR/PIIS
  SERIES-TWN (via open drive-train catalogue catalog/apex/gearbox_peii.csv@d2448df86e89bb4f6421a65d201d9b346be77789)
provenance:
  default: datasheet:Apex Dynamics, Planetary Gearbox New Generation P-Series, APEX-2025-06-PII/PIIR/PIIS
    SERIES-TWN, printed pages 02 (ordering code), 03 (PEII / PEIIR Gearbox Performance),
    04 (PEII Gearbox Inertia), 43 (glossary) (via open drive-train catalogue catalog/apex/gearbox_peii.csv@d2448df86e89bb4f6421a65d201d9b346be77789)
notes:
- 'PEII155, motor_frame 19, 1 stage: row: inertia table has no 1-stage value for bore
  19 although the 2-stage column has one, so no such 1-stage row exists; the meta
  reports no misprints in the extracted values'
