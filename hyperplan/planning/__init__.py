"""What a planning job is and what it returns: jobs, run records, statuses, seeds, the
planner catalogue, paths and their re-validation. Nothing here imports OMPL."""
