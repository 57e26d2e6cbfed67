"""HyperPlan: motion planner selection and parameter tuning as hyperparameter optimization."""

__version__ = "0.1.0"
