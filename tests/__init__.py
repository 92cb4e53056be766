"""A package, so that the test packages below import by their full names (tests.fmpy...):
without it tests/fmpy would import as a top-level `fmpy` and hide fmpy itself."""
