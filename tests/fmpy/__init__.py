"""The Python tests of the archives and of the smc_cosim package (`python -m pytest -q
tests/fmpy` from the repository root), by what they test: importers (each importer and
platform on the archives as they are shipped), physics (what the models compute, in the
loop and alone) and package (the commands, the master, the outputs, the sweeps and the
analyses). runners holds the importers' runners that the tests drive."""
