# The bad-input corpus: every file set here is wrong in one way (its name says how), except
# the controls (code 0). tests/test_bad_inputs.py runs each `argv` through mdsel.cli.main
# from this folder and checks: the exit code (docs/errors.md), exactly one line on stderr
# starting `mdsel: error:` (none for code 0), no traceback, and every `contains` substring.
# Case files reach the shipped catalogs as ../../../catalogs/...
- id: cat_sidecar_malformed_yaml
  argv: [catalog, check, cat_sidecar_malformed_yaml.csv]
  code: 3
  contains: [cat_sidecar_malformed_yaml.yaml, line 3, malformed YAML]
- id: cat_sidecar_binary
  argv: [catalog, check, cat_sidecar_binary.csv]
  code: 3
  contains: [cat_sidecar_binary.yaml, not a text file]
- id: cat_sidecar_missing
  argv: [catalog, check, cat_sidecar_missing.csv]
  code: 3
  contains: [cat_sidecar_missing.csv, missing sidecar cat_sidecar_missing.yaml]
- id: cat_sidecar_not_mapping
  argv: [catalog, check, cat_sidecar_not_mapping.csv]
  code: 3
  contains: [cat_sidecar_not_mapping.yaml, expected a mapping, got a list]
- id: cat_sidecar_misspelled_key
  argv: [catalog, check, cat_sidecar_misspelled_key.csv]
  code: 3
  contains: [cat_sidecar_misspelled_key.yaml, unknown key 'manufacterer', 'did you mean ''manufacturer''?']
- id: cat_sidecar_missing_kind
  argv: [catalog, check, cat_sidecar_missing_kind.csv]
  code: 3
  contains: [cat_sidecar_missing_kind.yaml, missing required key 'kind']
- id: cat_sidecar_unknown_kind
  argv: [catalog, check, cat_sidecar_unknown_kind.csv]
  code: 3
  contains: [cat_sidecar_unknown_kind.yaml, kind 'motors' is not one of, 'did you mean ''motor''?']
- id: cat_sidecar_bad_provenance
  argv: [catalog, check, cat_sidecar_bad_provenance.csv]
  code: 3
  contains: [cat_sidecar_bad_provenance.yaml, provenance 'guessed', '''default''']
- id: cat_sidecar_provenance_misspelled_key
  argv: [catalog, check, cat_sidecar_provenance_misspelled_key.csv]
  code: 3
  contains: [cat_sidecar_provenance_misspelled_key.yaml, unknown key 'defualt', 'did you mean ''default''?']
- id: cat_sidecar_provenance_columns_list
  argv: [catalog, check, cat_sidecar_provenance_columns_list.csv]
  code: 3
  contains: [cat_sidecar_provenance_columns_list.yaml, columns must map column names to provenances]
- id: cat_sidecar_provenance_unknown_column
  argv: [catalog, check, cat_sidecar_provenance_unknown_column.csv]
  code: 3
  contains: [cat_sidecar_provenance_unknown_column.csv, provenance given for unknown column 'R_mohm']
- id: cat_sidecar_unknown_completion_rule
  argv: [catalog, check, cat_sidecar_unknown_completion_rule.csv]
  code: 3
  contains: [cat_sidecar_unknown_completion_rule.csv, unknown completion rule 'phase_u4', 'did you mean ''phase_u3''?']
- id: cat_sidecar_completion_not_list
  argv: [catalog, check, cat_sidecar_completion_not_list.csv]
  code: 3
  contains: [cat_sidecar_completion_not_list.yaml, completion must be a list of rule names]
- id: cat_sidecar_sorted_not_bool
  argv: [catalog, check, cat_sidecar_sorted_not_bool.csv]
  code: 3
  contains: [cat_sidecar_sorted_not_bool.yaml, sorted must be true or false, '''sometimes''']
- id: cat_sidecar_bad_motor_type
  argv: [catalog, check, cat_sidecar_bad_motor_type.csv]
  code: 3
  contains: [cat_sidecar_bad_motor_type.yaml, 'motor_type ''AC induction'' is not one of PMSM, DC, BLDC']
- id: cat_inverter_bad_switching_frequency
  argv: [catalog, check, cat_inverter_bad_switching_frequency.csv]
  code: 3
  contains: [cat_inverter_bad_switching_frequency.yaml, switching_frequency_Hz must be a positive number, '''fast''']
- id: cat_empty_file
  argv: [catalog, check, cat_empty_file.csv]
  code: 3
  contains: [cat_empty_file.csv, empty file]
- id: cat_header_only
  argv: [catalog, check, cat_header_only.csv]
  code: 3
  contains: [cat_header_only.csv, no components]
- id: cat_binary_file
  argv: [catalog, check, cat_binary_file.csv]
  code: 3
  contains: [cat_binary_file.csv, not a text file]
- id: cat_not_utf8
  argv: [catalog, check, cat_not_utf8.csv]
  code: 3
  contains: [cat_not_utf8.csv, not UTF-8]
- id: cat_file_missing
  argv: [catalog, check, cat_file_missing.csv]
  code: 3
  contains: [cat_file_missing.csv, file not found]
- id: cat_is_a_directory
  argv: [catalog, check, cat_is_a_directory.csv]
  code: 3
  contains: [cat_is_a_directory.csv, not a file]
- id: cat_unclosed_quote
  argv: [catalog, check, cat_unclosed_quote.csv]
  code: 3
  contains: [cat_unclosed_quote.csv, line 3, malformed CSV, unclosed quote]
- id: cat_row_too_many_cells
  argv: [catalog, check, cat_row_too_many_cells.csv]
  code: 3
  contains: [cat_row_too_many_cells.csv, line 3, '12 cells, the header (line 1) has 11']
- id: cat_row_too_few_cells
  argv: [catalog, check, cat_row_too_few_cells.csv]
  code: 3
  contains: [cat_row_too_few_cells.csv, line 3, '9 cells, the header (line 1) has 11']
- id: cat_decimal_comma
  argv: [catalog, check, cat_decimal_comma.csv]
  code: 3
  contains: [cat_decimal_comma.csv, line 3, 12 cells, decimal comma]
- id: cat_duplicate_column
  argv: [catalog, check, cat_duplicate_column.csv]
  code: 3
  contains: [cat_duplicate_column.csv, line 1, column 'R_ohm' appears twice]
- id: cat_missing_name_column
  argv: [catalog, check, cat_missing_name_column.csv]
  code: 3
  contains: [cat_missing_name_column.csv, missing required column 'name']
- id: cat_missing_required_column
  argv: [catalog, check, cat_missing_required_column.csv]
  code: 3
  contains: [cat_missing_required_column.csv, 'missing required column for a motor: J_m_kgm2']
- id: cat_unknown_unit
  argv: [catalog, check, cat_unknown_unit.csv]
  code: 3
  contains: [cat_unknown_unit.csv, column 'J_m_kgmm2', unknown unit 'kgmm2', did you mean]
- id: cat_missing_unit
  argv: [catalog, check, cat_missing_unit.csv]
  code: 3
  contains: [cat_missing_unit.csv, column 'R', no unit in the column name]
- id: cat_rpm_not_a_speed
  argv: [catalog, check, cat_rpm_not_a_speed.csv]
  code: 3
  contains: [cat_rpm_not_a_speed.csv, column 'M_n_rpm', only speeds n_* may be given in rpm]
- id: cat_inconsistent_units_same_quantity
  argv: [catalog, check, cat_inconsistent_units_same_quantity.csv]
  code: 3
  contains: [cat_inconsistent_units_same_quantity.csv, column 'omega_n_rad_s' gives omega_n_rad_s a second time, '''n_n_rpm''']
- id: cat_prov_column_without_value
  argv: [catalog, check, cat_prov_column_without_value.csv]
  code: 3
  contains: [cat_prov_column_without_value.csv, column 'L_mH.prov' has no value column 'L_mH']
- id: cat_negative_inertia
  argv: [catalog, check, cat_negative_inertia.csv]
  code: 3
  contains: [cat_negative_inertia.csv, line 3 (BM2), J_m_kgm2 (column J_m_kgcm2), must be positive]
- id: cat_zero_inertia
  argv: [catalog, check, cat_zero_inertia.csv]
  code: 3
  contains: [cat_zero_inertia.csv, line 2 (BM1), J_m_kgm2, = 0 must be positive]
- id: cat_infinite_inertia
  argv: [catalog, check, cat_infinite_inertia.csv]
  code: 3
  contains: [cat_infinite_inertia.csv, line 3, '''J_m_kgcm2''', not finite]
- id: cat_negative_resistance
  argv: [catalog, check, cat_negative_resistance.csv]
  code: 3
  contains: [cat_negative_resistance.csv, line 4 (BM3), R_ohm = -1 must be positive]
- id: cat_zero_torque_constant
  argv: [catalog, check, cat_zero_torque_constant.csv]
  code: 3
  contains: [cat_zero_torque_constant.csv, line 2 (BM1), k_t1, = 0 must be positive]
- id: cat_positive_k_t2
  argv: [catalog, check, cat_positive_k_t2.csv]
  code: 3
  contains: [cat_positive_k_t2.csv, line 2 (BM1), k_t2, must be <= 0]
- id: cat_negative_mass
  argv: [catalog, check, cat_negative_mass.csv]
  code: 3
  contains: [cat_negative_mass.csv, line 4 (BM3), mass_kg = -4 must not be negative]
- id: cat_non_numeric_word
  argv: [catalog, check, cat_non_numeric_word.csv]
  code: 3
  contains: [cat_non_numeric_word.csv, line 3, '''mass_kg''', '''heavy'' is not a number']
- id: cat_quoted_decimal_comma
  argv: [catalog, check, cat_quoted_decimal_comma.csv]
  code: 3
  contains: [cat_quoted_decimal_comma.csv, line 3, '''M_n_Nm''', '''2,0'' is not a number']
- id: cat_nan_value
  argv: [catalog, check, cat_nan_value.csv]
  code: 3
  contains: [cat_nan_value.csv, line 3, '''R_ohm''', '''nan'' is not finite']
- id: cat_reducer_efficiency_above_one
  argv: [catalog, check, cat_reducer_efficiency_above_one.csv]
  code: 3
  contains: [cat_reducer_efficiency_above_one.csv, line 3 (G5), 'eta_dir (column eta_r) = 1.2 must be in (0, 1]']
- id: cat_reducer_efficiency_zero
  argv: [catalog, check, cat_reducer_efficiency_zero.csv]
  code: 3
  contains: [cat_reducer_efficiency_zero.csv, line 3 (G5), 'eta_inv = 0 must be in (0, 1]']
- id: cat_reducer_negative_ratio
  argv: [catalog, check, cat_reducer_negative_ratio.csv]
  code: 3
  contains: [cat_reducer_negative_ratio.csv, line 2 (Gm), beta = -3 must be positive]
- id: cat_inverter_negative_current
  argv: [catalog, check, cat_inverter_negative_current.csv]
  code: 3
  contains: [cat_inverter_negative_current.csv, line 2 (I1), I_max_A = -4.7 must be positive]
- id: cat_inverter_negative_loss
  argv: [catalog, check, cat_inverter_negative_loss.csv]
  code: 3
  contains: [cat_inverter_negative_loss.csv, line 3 (I2), k_i0 (column k_i0_W) = -60 must not be negative]
- id: cat_bad_cell_provenance
  argv: [catalog, check, cat_bad_cell_provenance.csv]
  code: 3
  contains: [cat_bad_cell_provenance.csv, line 3, R_ohm.prov, '''from a forum'' is not a provenance']
- id: cat_duplicate_name
  argv: [catalog, check, cat_duplicate_name.csv]
  code: 3
  contains: [cat_duplicate_name.csv, line 4, duplicate component name 'BM2', first on line 3]
- id: cat_empty_name
  argv: [catalog, check, cat_empty_name.csv]
  code: 3
  contains: [cat_empty_name.csv, line 3, empty name]
- id: cat_unsorted_size_index
  argv: [catalog, check, cat_unsorted_size_index.csv]
  code: 3
  contains: [cat_unsorted_size_index.csv, line 4 (BM2), M_n_Nm 2 is not above the previous row's 4, sorted by the size index]
- id: cat_equal_size_index
  argv: [catalog, check, cat_equal_size_index.csv]
  code: 3
  contains: [cat_equal_size_index.csv, line 4 (BM3), is not above the previous row's 2]
- id: cat_incomplete_motor
  argv: [catalog, check, cat_incomplete_motor.csv]
  code: 3
  contains: [cat_incomplete_motor.csv, 'BM1: R_ohm is not given and no completion rule provides it']
- id: cat_peak_beyond_vertex
  argv: [catalog, check, cat_peak_beyond_vertex.csv]
  code: 3
  contains: [cat_peak_beyond_vertex.csv, 'line 3 (BM2): M_max_Nm 50 N m lies beyond the vertex', Eq. 6-8]
- id: cat_stall_below_rated
  argv: [catalog, check, cat_stall_below_rated.csv]
  code: 3
  contains: [cat_stall_below_rated.csv, line 2 (BM1), M_0_Nm = 0.9 is below M_n_Nm = 1, outside the continuous-service limit]
- id: catalog_rated_outside_limit
  argv: [catalog, check, catalog_rated_outside_limit.csv]
  code: 3
  contains: [catalog_rated_outside_limit.csv, line 3 (BM2), M_n_Nm = 2 N m, "outside the motor's own continuous-service limit", M_lim(omega_n) = 0 N m]
- id: cat_good_motors
  argv: [catalog, check, cat_good_motors.csv]
  code: 0
  contains: []
- id: cat_one_member_family
  argv: [catalog, check, cat_one_member_family.csv]
  code: 0
  contains: []
- id: case_malformed_yaml
  argv: [evaluate, case_malformed_yaml.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_malformed_yaml.yaml, line 7, malformed YAML]
- id: case_tab_indentation
  argv: [evaluate, case_tab_indentation.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_tab_indentation.yaml, line 6, malformed YAML, '''\t''']
- id: case_binary_file
  argv: [evaluate, case_binary_file.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_binary_file.yaml, not a text file]
- id: case_yaml_invalid_date
  argv: [evaluate, case_yaml_invalid_date.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_yaml_invalid_date.yaml, malformed YAML, a value cannot be read, month must be in 1..12]
- id: case_not_utf8
  argv: [evaluate, case_not_utf8.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_not_utf8.yaml, not UTF-8]
- id: case_empty_file
  argv: [evaluate, case_empty_file.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_empty_file.yaml, expected a mapping at the top level]
- id: case_top_level_list
  argv: [evaluate, case_top_level_list.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_top_level_list.yaml, expected a mapping at the top level]
- id: case_missing_file
  argv: [evaluate, case_missing_file.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_missing_file.yaml, file not found]
- id: case_is_a_directory
  argv: [evaluate, case_is_a_directory.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_is_a_directory.yaml, not a file]
- id: case_misspelled_top_key
  argv: [evaluate, case_misspelled_top_key.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_misspelled_top_key.yaml, unknown key 'objectiv', 'did you mean ''objective''?']
- id: case_missing_catalogs
  argv: [evaluate, case_missing_catalogs.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_missing_catalogs.yaml, missing required key 'catalogs']
- id: case_catalogs_not_mapping
  argv: [evaluate, case_catalogs_not_mapping.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_catalogs_not_mapping.yaml, 'catalogs: expected a mapping']
- id: case_misspelled_catalog_key
  argv: [evaluate, case_misspelled_catalog_key.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_misspelled_catalog_key.yaml, 'catalogs: unknown key ''reducer''', 'did you mean ''reducers''?']
- id: case_misspelled_bus_key
  argv: [evaluate, case_misspelled_bus_key.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_misspelled_bus_key.yaml, 'bus: unknown key ''regen''', 'did you mean ''regeneration''?']
- id: case_bus_not_mapping
  argv: [evaluate, case_bus_not_mapping.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_bus_not_mapping.yaml, 'bus: expected a mapping']
- id: case_optimizer_misspelled_key
  argv: [evaluate, case_optimizer_misspelled_key.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_optimizer_misspelled_key.yaml, 'optimizer: unknown key ''n_start''', 'did you mean ''n_starts''?']
- id: case_optimizer_not_mapping
  argv: [evaluate, case_optimizer_not_mapping.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_optimizer_not_mapping.yaml, 'optimizer: expected a mapping']
- id: case_axis_misspelled_key
  argv: [evaluate, case_axis_misspelled_key.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_axis_misspelled_key.yaml, 'axes[0]: unknown key ''mechanisn''', 'did you mean ''mechanism''?']
- id: case_axis_missing_load
  argv: [evaluate, case_axis_missing_load.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_axis_missing_load.yaml, 'axes[0]: missing required key ''load''']
- id: case_misspelled_load_key
  argv: [evaluate, case_misspelled_load_key.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_misspelled_load_key.yaml, 'axes[0].load: unknown key ''J_kg_m2''', 'did you mean ''J_kgm2''?']
- id: case_misspelled_segment_key
  argv: [evaluate, case_misspelled_segment_key.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_misspelled_segment_key.yaml, 'segments[0]: unknown key ''duraton_s''', 'did you mean ''duration_s''?']
- id: case_winch_misspelled_key
  argv: [evaluate, case_winch_misspelled_key.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_winch_misspelled_key.yaml, 'axes[0].load: unknown key ''dt''', 'did you mean ''dt_s''?']
- id: case_linkage_misspelled_key
  argv: [evaluate, case_linkage_misspelled_key.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_linkage_misspelled_key.yaml, 'axes[0].load: unknown key ''J_harmonic''', 'did you mean ''J_harmonics''?']
- id: case_csv_load_misspelled_key
  argv: [evaluate, case_csv_load_misspelled_key.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_csv_load_misspelled_key.yaml, 'axes[0].load: unknown key ''periodical''', 'did you mean ''periodic''?']
- id: case_unknown_load_type
  argv: [evaluate, case_unknown_load_type.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_unknown_load_type.yaml, unknown load type 'motoin', 'did you mean ''motion''?']
- id: case_load_not_mapping
  argv: [evaluate, case_load_not_mapping.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_load_not_mapping.yaml, 'axes[0].load: a load spec must be a mapping']
- id: case_bad_regeneration
  argv: [evaluate, case_bad_regeneration.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_bad_regeneration.yaml, 'bus: regeneration ''partial'' is not one of net, none, shared_bus']
- id: case_bad_objective
  argv: [evaluate, case_bad_objective.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_bad_objective.yaml, objective 'energie' is not one of, 'did you mean ''energy''?']
- id: case_bad_thermal
  argv: [evaluate, case_bad_thermal.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_bad_thermal.yaml, 'thermal ''rms'' is not one of rms_torque, losses']
- id: case_fs_mismatch
  argv: [evaluate, case_fs_mismatch.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_fs_mismatch.yaml, 'bus: f_s_Hz 10000 does not match the inverter catalog''s 5000 Hz', br_acoposmulti_5kHz.csv]
- id: case_fs_not_a_number
  argv: [evaluate, case_fs_not_a_number.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_fs_not_a_number.yaml, 'bus: f_s_Hz must be a positive number', '''fast''']
- id: case_vdc_not_a_number
  argv: [evaluate, case_vdc_not_a_number.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_vdc_not_a_number.yaml, 'bus: V_DC_V must be a positive number', '''high''']
- id: case_optimizer_n_starts_string
  argv: [evaluate, case_optimizer_n_starts_string.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_optimizer_n_starts_string.yaml, 'optimizer: n_starts must be an integer from 0 to 1,000', '''many''']
- id: case_optimizer_seed_float
  argv: [evaluate, case_optimizer_seed_float.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_optimizer_seed_float.yaml, 'optimizer: seed must be an integer from 0', '1.5']
- id: case_optimizer_grid_zero
  argv: [evaluate, case_optimizer_grid_zero.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_optimizer_grid_zero.yaml, 'optimizer: grid must be an integer from 2 to 1,000', got 0]
- id: case_optimizer_bad_fit
  argv: [evaluate, case_optimizer_bad_fit.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_optimizer_bad_fit.yaml, 'optimizer: fit ''interpolate'' is not one of', 'did you mean ''interpolation''?']
- id: case_direct_drive_not_bool
  argv: [evaluate, case_direct_drive_not_bool.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_direct_drive_not_bool.yaml, direct_drive must be true or false, '''maybe''']
- id: case_axes_empty
  argv: [evaluate, case_axes_empty.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_axes_empty.yaml, axes must be a non-empty list]
- id: case_axes_missing
  argv: [evaluate, case_axes_missing.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_axes_missing.yaml, axes must be a non-empty list]
- id: case_duplicate_axis_name
  argv: [evaluate, case_duplicate_axis_name.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_duplicate_axis_name.yaml, 'axes[1]: duplicate axis name ''ax''']
- id: case_axes_and_axes_from
  argv: [evaluate, case_axes_and_axes_from.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_axes_and_axes_from.yaml, 'give either axes or axes_from, not both']
- id: case_axes_from_missing
  argv: [evaluate, case_axes_from_missing.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [no_such_axes.yaml, file not found]
- id: case_load_negative_inertia
  argv: [evaluate, case_load_negative_inertia.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_load_negative_inertia.yaml, 'axes[0].load: J_kgm2 must be >= 0, got -2']
- id: case_load_efficiency_above_one
  argv: [evaluate, case_load_efficiency_above_one.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_load_efficiency_above_one.yaml, 'axes[0].load: eta must be <= 1, got 1.1']
- id: case_load_not_a_number
  argv: [evaluate, case_load_not_a_number.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_load_not_a_number.yaml, 'axes[0].load: J_kgm2 must be a finite number', '''heavy''']
- id: case_load_infinite
  argv: [evaluate, case_load_infinite.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_load_infinite.yaml, 'C_ext_Nm must be a finite number, got inf']
- id: case_load_bad_law
  argv: [evaluate, case_load_bad_law.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_load_bad_law.yaml, 'segments[0]: law must be one of', 'did you mean ''cycloidal''?']
- id: case_winch_negative_radius
  argv: [evaluate, case_winch_negative_radius.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_winch_negative_radius.yaml, 'axes[0].load: r_m must be > 0, got -0.15']
- id: case_profile_periodic_not_bool
  argv: [evaluate, case_profile_periodic_not_bool.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_profile_periodic_not_bool.yaml, periodic must be true or false, '''yes please''']
- id: case_motor_catalog_missing
  argv: [evaluate, case_motor_catalog_missing.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_motor_catalog_missing.yaml, catalogs.motors, '''../../../catalogs/phase_u3_2500rpm.csv'' does not exist']
- id: case_motor_catalog_not_a_path
  argv: [evaluate, case_motor_catalog_not_a_path.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_motor_catalog_not_a_path.yaml, 'catalogs.motors[0]: expected a file path, got 42']
- id: case_compatibility_missing
  argv: [evaluate, case_compatibility_missing.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_compatibility_missing.yaml, catalogs.compatibility, '''compat_missing.csv'' does not exist']
- id: case_compatibility_not_a_path
  argv: [evaluate, case_compatibility_not_a_path.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_compatibility_not_a_path.yaml, 'catalogs.compatibility[0]: expected a file path, got 5']
- id: case_reducer_file_as_motors
  argv: [evaluate, case_reducer_file_as_motors.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_reducer_file_as_motors.yaml, 'catalogs.motors: lenze_gfl06.csv is a reducer catalog, listed as motors']
- id: case_motor_file_as_inverters
  argv: [evaluate, case_motor_file_as_inverters.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_motor_file_as_inverters.yaml, 'catalogs.inverters: elau_sh_forced.csv is a motor catalog, listed as inverters']
- id: case_two_inverter_catalogs
  argv: [evaluate, case_two_inverter_catalogs.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_two_inverter_catalogs.yaml, 'catalogs.inverters: give at most one inverter catalog']
- id: case_motor_in_two_catalogs
  argv: [evaluate, case_motor_in_two_catalogs.yaml, --motor, M2, --reducer, R6]
  code: 3
  contains: [case_motor_in_two_catalogs.yaml, 'catalogs: motor ''U307F20'' appears in two of the case''s motor catalogs']
- id: case_bad_motor_catalog
  argv: [evaluate, case_bad_motor_catalog.yaml, --motor, M2, --reducer, R6]
  code: 3
  contains: [cat_negative_resistance.csv, 'line 4 (BM3): R_ohm = -1 must be positive']
- id: case_binary_motor_catalog
  argv: [evaluate, case_binary_motor_catalog.yaml, --motor, M2, --reducer, R6]
  code: 3
  contains: [cat_binary_file.csv, not a text file]
- id: case_unknown_motor
  argv: [evaluate, case_good.yaml, --motor, U307F31, --reducer, R6]
  code: 4
  contains: [case_good.yaml, no motor named 'U307F31', 'did you mean ''U307F30''?']
- id: case_unknown_reducer
  argv: [evaluate, case_good.yaml, --motor, M2, --reducer, R66]
  code: 4
  contains: [case_good.yaml, no reducer named 'R66']
- id: case_unknown_axis
  argv: [evaluate, case_good.yaml, --motor, M2, --reducer, R6, --axis, axx]
  code: 4
  contains: [case_good.yaml, no axis named 'axx', 'did you mean ''ax''?']
- id: case_profile_time_not_increasing
  argv: [evaluate, case_profile_time_not_increasing.yaml, --motor, M2, --reducer, R6]
  code: 5
  contains: [profile_time_not_increasing.csv, line 4, '''t_s''', strictly increasing]
- id: case_profile_not_periodic
  argv: [evaluate, case_profile_not_periodic.yaml, --motor, M2, --reducer, R6]
  code: 5
  contains: [profile_not_periodic.csv, line 4, not periodic, 'periodic: false']
- id: case_profile_empty
  argv: [evaluate, case_profile_empty.yaml, --motor, M2, --reducer, R6]
  code: 5
  contains: [profile_empty.csv, empty file]
- id: case_profile_header_only
  argv: [evaluate, case_profile_header_only.yaml, --motor, M2, --reducer, R6]
  code: 5
  contains: [profile_header_only.csv, 'at least two data rows, found 0']
- id: case_profile_nan
  argv: [evaluate, case_profile_nan.yaml, --motor, M2, --reducer, R6]
  code: 5
  contains: [profile_nan.csv, line 3, '''omega_l_rad_s''', NaN]
- id: case_profile_misspelled_column
  argv: [evaluate, case_profile_misspelled_column.yaml, --motor, M2, --reducer, R6]
  code: 5
  contains: [profile_misspelled_column.csv, unknown column 'omega_l_dot_rad_s', 'did you mean ''omega_l_dot_rad_s2''?']
- id: case_profile_missing_column
  argv: [evaluate, case_profile_missing_column.yaml, --motor, M2, --reducer, R6]
  code: 5
  contains: [profile_missing_torque.csv, missing column 'L_Nm']
- id: case_profile_missing_file
  argv: [evaluate, case_profile_missing_file.yaml, --motor, M2, --reducer, R6]
  code: 5
  contains: [profile_nowhere.csv, file not found]
- id: case_profile_binary
  argv: [evaluate, case_profile_binary.yaml, --motor, M2, --reducer, R6]
  code: 5
  contains: [profile_binary.csv, not a text file]
- id: case_profile_ragged_row
  argv: [evaluate, case_profile_ragged_row.yaml, --motor, M2, --reducer, R6]
  code: 5
  contains: [profile_ragged_row.csv, line 3, '2 cells, the header has 3']
- id: case_good
  argv: [evaluate, case_good.yaml, --motor, M2, --reducer, R6]
  code: 0
  contains: []
# --- limits and YAML traps (issue 11) ---
- id: case_yaml_alias_bomb
  argv: [evaluate, case_yaml_alias_bomb.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_yaml_alias_bomb.yaml, 'name: expands (through aliases)', '10,000,000 characters, the limit']
- id: case_yaml_recursive_alias
  argv: [evaluate, case_yaml_recursive_alias.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_yaml_recursive_alias.yaml, line 1, alias refers to itself]
- id: case_yaml_too_deep
  argv: [evaluate, case_yaml_too_deep.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_yaml_too_deep.yaml, 'description: nested more than 64 levels deep, the limit']
- id: case_duplicate_objective
  argv: [evaluate, case_duplicate_objective.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_duplicate_objective.yaml, line 9, "key 'objective' is given twice", first on line 1]
- id: case_duplicate_axes
  argv: [evaluate, case_duplicate_axes.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_duplicate_axes.yaml, line 8, "key 'axes' is given twice", first on line 5]
- id: case_duplicate_motors
  argv: [evaluate, case_duplicate_motors.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_duplicate_motors.yaml, line 4, "key 'motors' is given twice", first on line 2]
- id: case_float_as_text
  argv: [evaluate, case_float_as_text.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_float_as_text.yaml, 'axes[0].load', dt_s, "YAML reads '1e-3' as text", write 1.0e-3]
- id: case_optimizer_n_starts_float_text
  argv: [evaluate, case_optimizer_n_starts_float_text.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_optimizer_n_starts_float_text.yaml, 'optimizer: n_starts', "YAML reads '1e11' as text"]
- id: case_optimizer_n_starts_huge
  argv: [evaluate, case_optimizer_n_starts_huge.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_optimizer_n_starts_huge.yaml, 'optimizer: n_starts must be an integer from 0 to 1,000', '100000000000']
- id: case_optimizer_grid_huge
  argv: [evaluate, case_optimizer_grid_huge.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_optimizer_grid_huge.yaml, 'optimizer: grid must be an integer from 2 to 1,000', '100000']
- id: case_dt_too_fine
  argv: [evaluate, case_dt_too_fine.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_dt_too_fine.yaml, 'axes[0].load: dt_s', 'more than 1,000,000 samples, the limit']
- id: case_dt_too_coarse
  argv: [evaluate, case_dt_too_coarse.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_dt_too_coarse.yaml, 'axes[0].load: dt_s: a step of 1e+06 s is longer than the shortest move, segments[0] (0.5 s)', 'use a step of at most 0.5 s']
- id: case_huge_external_torque
  argv: [evaluate, case_huge_external_torque.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_huge_external_torque.yaml, 'axes[0].load: C_ext_Nm = 1e+300', the limit]
- id: case_tiny_efficiency
  argv: [evaluate, case_tiny_efficiency.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_tiny_efficiency.yaml, 'axes[0].load: eta = 1e-300', the limit]
- id: case_tiny_duration
  argv: [evaluate, case_tiny_duration.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_tiny_duration.yaml, 'axes[0].load.segments[0]: duration_s = 1e-300', the limit]
- id: case_load_overflows
  argv: [evaluate, case_load_overflows.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_load_overflows.yaml, 'axes[0].load', 'L = ', 'beyond ±1e+100, the limit']
- id: case_profile_semicolons
  argv: [evaluate, case_profile_semicolons.yaml, --motor, M2, --reducer, R6]
  code: 5
  contains: [profile_semicolons.csv, line 1, separated by semicolons, by commas]
- id: cat_semicolon_separated
  argv: [catalog, check, cat_semicolon_separated.csv]
  code: 3
  contains: [cat_semicolon_separated.csv, line 1, separated by semicolons, by commas]
- id: cat_tab_separated
  argv: [catalog, check, cat_tab_separated.csv]
  code: 3
  contains: [cat_tab_separated.csv, line 1, separated by tabs, by commas]
- id: case_reducer_prefix_suggestion
  argv: [evaluate, case_good.yaml, --motor, M2, --reducer, GFL06-i45]
  code: 4
  contains: [case_good.yaml, no reducer named 'GFL06-i45', "did you mean 'GFL06-i45.963'?"]
# --- physically impossible catalog data (issue 11, mdsel/catalog/checks.py) ---
- id: cat_peak_below_rated
  argv: [catalog, check, cat_peak_below_rated.csv]
  code: 3
  contains: [cat_peak_below_rated.csv, line 4 (BM3), M_max_Nm = 3.5 is below M_n_Nm = 4, peak torque]
- id: cat_max_speed_below_rated
  argv: [catalog, check, cat_max_speed_below_rated.csv]
  code: 3
  contains: [cat_max_speed_below_rated.csv, line 3 (BM2), column n_max_rpm, outside its own limit curve]
- id: cat_max_speed_infinite
  argv: [catalog, check, cat_max_speed_infinite.csv]
  code: 3
  contains: [cat_max_speed_infinite.csv, line 4 (BM3), column n_max_rpm, is infinite]
- id: cat_misspelled_mass
  argv: [catalog, check, cat_misspelled_mass.csv]
  code: 3
  contains: [cat_misspelled_mass.csv, "line 1, column 'mas_kg' is not a known quantity", "did you mean 'mass_kg'?"]
# --- sampling resolves every segment, for every load builder (issue 11, mdsel/load/) ---
- id: load_winch_dt_coarse
  argv: [evaluate, load_winch_dt_coarse.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [load_winch_dt_coarse.yaml, 'axes[0].load: dt_s: a step of 1e+06 s is longer than the shortest crossing of a medium (14.08 s in the air)', use a step of at most 14.08 s]
- id: load_belt_dt_coarse
  argv: [evaluate, load_belt_dt_coarse.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [load_belt_dt_coarse.yaml, 'axes[0].load: dt_s: a step of 1e+06 s is longer than the shortest move, segments[0] (0.5 s)']
- id: load_belt_dt_fine
  argv: [evaluate, load_belt_dt_fine.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [load_belt_dt_fine.yaml, 'axes[0].load: dt_s: a step of 1e-09 s over 1 s gives more than 1,000,000 samples, the limit', use a step of at least 1e-06 s]
- id: load_robot_samples_huge
  argv: [evaluate, load_robot_samples_huge.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [load_robot_samples_huge.yaml, 'axes[0].load: samples = 100,000,000,000 is beyond 1,000,000, the limit']
- id: load_linkage_samples_huge
  argv: [evaluate, load_linkage_samples_huge.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [load_linkage_samples_huge.yaml, 'axes[0].load: samples = 100,000,000,000 is beyond 1,000,000, the limit']
- id: load_modes_dt_coarse
  argv: [evaluate, load_modes_dt_coarse.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [load_modes_dt_coarse.yaml, 'axes[0].load.modes[0].load: dt_s: a step of 0.6 s is longer than the shortest move, segments[0] (0.5 s)']
- id: load_linkage_huge_cycle
  argv: [evaluate, load_linkage_huge_cycle.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [load_linkage_huge_cycle.yaml, 'axes[0].load: t_c_s = 1e+300 is outside [1e-09, 1e+09], the limit']
# issue 23: duplicate and short rows in every catalog kind, with file and line
- id: cat_reducer_duplicate_row
  argv: [catalog, check, cat_reducer_duplicate_row.csv]
  code: 3
  contains: [cat_reducer_duplicate_row.csv, line 4, duplicate component name 'GB5', first on line 3]
- id: cat_reducer_short_row
  argv: [catalog, check, cat_reducer_short_row.csv]
  code: 3
  contains: [cat_reducer_short_row.csv, line 3, '3 cells, the header (line 1) has 5']
- id: cat_inverter_duplicate_row
  argv: [catalog, check, cat_inverter_duplicate_row.csv]
  code: 3
  contains: [cat_inverter_duplicate_row.csv, line 4, duplicate component name 'INV2', first on line 3]
- id: cat_inverter_short_row
  argv: [catalog, check, cat_inverter_short_row.csv]
  code: 3
  contains: [cat_inverter_short_row.csv, line 3, '4 cells, the header (line 1) has 6']
- id: cat_motor_duplicate_row
  argv: [catalog, check, cat_motor_duplicate_row.csv]
  code: 3
  contains: [cat_motor_duplicate_row.csv, line 3, duplicate component name 'BM1', first on line 2]
- id: case_reducer_duplicate_row
  argv: [evaluate, case_reducer_duplicate_row.yaml, --motor, M2, --reducer, R1]
  code: 3
  contains: [cat_reducer_duplicate_row.csv, line 4, duplicate component name 'GB5']
# issue 23: the sample bound covers the sum over modes and axes, before allocating
- id: load_modes_too_many_samples
  argv: [evaluate, load_modes_too_many_samples.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [load_modes_too_many_samples.yaml, 'axes[0].load.modes[9].load: dt_s', '100,002 samples here, after 900,018', 'the limit for a whole case']
- id: case_axes_too_many_samples
  argv: [evaluate, case_axes_too_many_samples.yaml, --motor, M2, --reducer, R6, --axis, a1]
  code: 4
  contains: [case_axes_too_many_samples.yaml, 'axes[1].load: dt_s', '500,002 samples here, after 500,002']
# issue 23: seed_grid 1 is no grid (it was silently 2)
- id: case_seed_grid_one
  argv: [evaluate, case_seed_grid_one.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_seed_grid_one.yaml, 'optimizer: seed_grid must be 0', got 1]
# issue 20: the braking and supply catalogs of a case
- id: case_braking_resistors_wrong_kind
  argv: [evaluate, case_braking_resistors_wrong_kind.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_braking_resistors_wrong_kind.yaml, catalogs.braking_resistors, is a supply catalog, listed as braking_resistors]
- id: case_two_supply_catalogs
  argv: [evaluate, case_two_supply_catalogs.yaml, --motor, M2, --reducer, R6]
  code: 4
  contains: [case_two_supply_catalogs.yaml, catalogs.supply, give at most one supply catalog]
