"""The archives in every importer and on every platform: fmpy, fmi-sim, fmu-manipulation-
toolbox, libcosim, ecos, OMSimulator, plain C hosts, the binaries of each platform and the
log lines that importers show."""
