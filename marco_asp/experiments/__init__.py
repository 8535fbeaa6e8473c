"""Experiments: the corpus's scoring protocol run over corpus files (evaluation), the
ablations of rule modules, the paired comparison of two runs, statistics, runs on a Dask
cluster, and the reports and plots made of them.  The top of the library: it imports
every stage below and nothing imports it but the command line."""
