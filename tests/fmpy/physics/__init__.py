"""What the models compute: the paper's closed loop against its claims and an independent
monolithic simulation, the controller's options, more modes, the physical plant and each
archive alone."""
