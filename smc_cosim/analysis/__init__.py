"""`smc-cosim analyze`: where the observer pays off. One module per analysis (dwell, pareto,
physical, modes), what they share (shared) and the command line (cli)."""
