"""The smc_cosim package: the master, the run command and its outputs, the install, the
sweeps and the analyses, and its imports."""
