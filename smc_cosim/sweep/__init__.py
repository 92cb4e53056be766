"""`smc-cosim sweep`: Monte-Carlo and parameter sweeps of ClosedLoop.fmu on Dask distributed.
The specification (spec), the runs on the workers (batches), the cluster and its tasks
(cluster), the Parquet table (table), the figures (figures) and the command line (cli)."""
