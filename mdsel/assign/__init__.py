"""Assignment of commercial units to axes: the fewest-distinct-units MILP (``milp``) and the
procurement pool over many machines (``pool``). Knows nothing of catalogs or physics: it takes
per-axis tables of feasible units and their energies."""
