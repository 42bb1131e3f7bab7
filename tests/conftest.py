"""Project-wide test settings: every property test is derandomized, so runs are deterministic."""

from hypothesis import settings

settings.register_profile("spqr", derandomize=True, deadline=None, print_blob=True)
settings.load_profile("spqr")
