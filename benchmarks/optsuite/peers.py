"""Peers (placeholder replaced below)."""
RUNNERS = {}
def available(name): return False
