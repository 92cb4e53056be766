"""`python -m smc_cosim`: the same as the installed `smc-cosim` command."""

from .cli import main

main()
