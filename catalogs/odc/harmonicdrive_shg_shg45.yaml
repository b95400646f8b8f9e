kind: reducer
family: harmonicdrive_shg_shg45
manufacturer: Harmonic Drive
series: SHG SHG45
source: Harmonic Drive LLC, Reducer Catalog, Component Sets SHG/SHF, Engineering Data,
  TI-26121 REV 1 (via open drive-train catalogue catalog/harmonicdrive/gearbox_shg.csv@91d778b6f878db25c0b47bed9d082b13425a705c)
provenance:
  default: 'datasheet:Harmonic Drive LLC, Reducer Catalog, Component Sets SHG/SHF,
    Engineering Data, TI-26121 REV 1, pages 82 to 87: rating table 082-1 (SHG), dimensions
    085-1, hysteresis loss 086-2, torsional stiffness 086-4 and 087-1 (via open drive-train
    catalogue catalog/harmonicdrive/gearbox_shg.csv@91d778b6f878db25c0b47bed9d082b13425a705c)'
