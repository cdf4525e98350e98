"""Puts tests/ on sys.path (pytest's rootdir conftest rule), so every test can import the helpers
kept here, such as modelkit (random-weights models)."""
