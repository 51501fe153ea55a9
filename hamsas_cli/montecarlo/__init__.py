"""Floor 5: the tolerance study -- tolerance files, sampled variants reduced chunk by chunk,
and scale-out (local processes or a Dask scheduler)."""
