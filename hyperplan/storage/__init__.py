"""Where results live: the SQLite store, its lock, integrity, fingerprints and exports."""
