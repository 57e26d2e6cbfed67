"""Where evaluations run: a pool of local worker processes, or a Dask cluster.

Every evaluation ends with a status and, for the optimizer, a cost:

============  ======================================================  =================
status        when                                                    cost (loss)
============  ======================================================  =================
SUCCESS       the worker finished the job                             the loss function
TIMEOUT       the job ran past its wall limit; the worker was killed  +inf (worst)
CRASHED       the worker died (signal, exit) or hit a bug             +inf (worst)
MEMOUT        the worker ran out of its memory limit                  +inf (worst)
============  ======================================================  =================

The store keeps non-SUCCESS evaluations with a NULL loss and the records
that arrived before the end.
"""
