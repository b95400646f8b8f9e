kind: reducer
family: siemens_sp_sp100_b04
manufacturer: Siemens
series: SP+ SP100
description: motor bore 04 mm
source: Siemens, Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual,
  A5E54515894B AA (via open drive-train catalogue catalog/siemens/gearbox_sp.csv@1cd0a4e31779c9ae1193b808ab4203b05d154eac)
provenance:
  default: datasheet:Siemens, Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment
    Manual, A5E54515894B AA, chapter 6.5, Tables 6-61, 6-64, 6-66 to 6-68, 6-70 and
    chapter 6.5.2, pages 140 to 148 (via open drive-train catalogue catalog/siemens/gearbox_sp.csv@1cd0a4e31779c9ae1193b808ab4203b05d154eac)
notes:
- 'SP100|04|* and SP100|05|* (ratios 16-70): rated_output_torque_nm: rated torque
  347 N m exceeds max torque 278 N m; the max appears to be limited by the motor (about
  15 N m x 20 x 0.94); both kept as printed'
- 'SP100|04|100 and SP100|05|100: rated_output_torque_nm: same pattern: rated 259
  N m above max 207 N m; kept as printed'
