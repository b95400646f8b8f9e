kind: reducer
family: harmonicdrive_csf_csf11
manufacturer: Harmonic Drive
series: CSF CSF11
source: Harmonic Drive LLC, Reducer Catalog, Component Sets CSG/CSF, Engineering Data,
  TI-26108 REV 1 (via open drive-train catalogue catalog/harmonicdrive/gearbox_csf.csv@91d778b6f878db25c0b47bed9d082b13425a705c)
provenance:
  default: 'datasheet:Harmonic Drive LLC, Reducer Catalog, Component Sets CSG/CSF,
    Engineering Data, TI-26108 REV 1, pages 38 to 43: rating tables 038-1 (CSG), 038-2
    and 039-1 (CSF), dimensions 041-1, hysteresis loss 042-2, torsional stiffness
    042-4 and 043-1 (via open drive-train catalogue catalog/harmonicdrive/gearbox_csf.csv@91d778b6f878db25c0b47bed9d082b13425a705c)'
