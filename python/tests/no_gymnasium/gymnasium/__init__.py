# Put first on PYTHONPATH by the *_no_gymnasium ctest entries: gymnasium is
# then unimportable, as on a machine without it.
raise ImportError("gymnasium is hidden for this test (python/tests/no_gymnasium)")
