"""The runtime: the co-simulation master over fmpy, the wiring and start values, scenes and
scenarios, FMU parameters and modelDescriptions, the manifest, SSP and container packaging."""
