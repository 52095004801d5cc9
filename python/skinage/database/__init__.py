"""
The skin-aging profile database: every cell of a grid skin type x age x xi x sex x site computed
through the pipeline, by absorption reweighting where cells share their scattering, into a
resumable Zarr v3 store laid out through xarray (docs/database.md).

Modules
-------
- :mod:`skinage.database.cells`: the grid's axes, its cells and the seeds derived from their keys.
- :mod:`skinage.database.compute`: cells grouped by scattering key; one group computed (reweighted or direct).
- :mod:`skinage.database.store`: the store's layout, creation and cell writes.
- :mod:`skinage.database.build`: building (in process or on Dask), dry runs, verification, info.
- :mod:`skinage.database.query`: a subject's profile from the store (a cell, or interpolated), and exports.

Needs the ``database`` extra (zarr, xarray, dask): ``pip install 'skinage[database]'``.
"""
