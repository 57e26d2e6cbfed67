"""One optimization study: the run config, the main loop, losses, baselines, the incumbent's
configuration file and progress."""
