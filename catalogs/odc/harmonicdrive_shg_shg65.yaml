kind: reducer
family: harmonicdrive_shg_shg65
manufacturer: Harmonic Drive
series: SHG SHG65
source: Harmonic Drive LLC, Reducer Catalog, Component Sets SHG/SHF, Engineering Data,
  TI-26121 REV 1 (via open drive-train catalogue catalog/harmonicdrive/gearbox_shg.csv@91d778b6f878db25c0b47bed9d082b13425a705c)
provenance:
  default: 'datasheet:Harmonic Drive LLC, Reducer Catalog, Component Sets SHG/SHF,
    Engineering Data, TI-26121 REV 1, pages 82 to 87: rating table 082-1 (SHG), dimensions
    085-1, hysteresis loss 086-2, torsional stiffness 086-4 and 087-1 (via open drive-train
    catalogue catalog/harmonicdrive/gearbox_shg.csv@91d778b6f878db25c0b47bed9d082b13425a705c)'
notes:
- 'SHG65 (all ratios): inertia_at_input_kgm2: printed 46.5e-4 kg m2 where the CSG65
  has 46.8e-4; kept as printed'
