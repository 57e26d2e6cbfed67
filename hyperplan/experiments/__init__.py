"""Experiments over finished or fixed configurations: evaluate, Table I, portfolios,
benchmarks and reports."""
