import pytest


@pytest.fixture(scope="package")
def tiny_run(tiny_run_copy):
    """The session's real tiny optimization (Python engine, fetch_box), one copy for the export tests."""
    return tiny_run_copy("exports")
