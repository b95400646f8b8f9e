kind: reducer
family: harmonicdrive_csg_csg65
manufacturer: Harmonic Drive
series: CSG CSG65
source: Harmonic Drive LLC, Reducer Catalog, Component Sets CSG/CSF, Engineering Data,
  TI-26108 REV 1 (via open drive-train catalogue catalog/harmonicdrive/gearbox_csg.csv@8a1270b545206bbaba2d1883aa6a700cc196f1e9)
provenance:
  default: 'datasheet:Harmonic Drive LLC, Reducer Catalog, Component Sets CSG/CSF,
    Engineering Data, TI-26108 REV 1, pages 38 to 43: rating tables 038-1 (CSG), 038-2
    and 039-1 (CSF), dimensions 041-1, hysteresis loss 042-2, torsional stiffness
    042-4 and 043-1 (via open drive-train catalogue catalog/harmonicdrive/gearbox_csg.csv@8a1270b545206bbaba2d1883aa6a700cc196f1e9)'
