"""The closed loop run by importers other than the package's master, for the tests: fmpy's
container FMU, OMSimulator, fmi-sim, and the SSP engines (libcosim, ecos, fmpy's SSP runner)."""
