"""Co-simulation of the SwitchedManipulator and SmcDoController FMUs with fmpy: the master,
the scenarios, metrics and figures. Scripts and tests import it; it runs only the archives."""
