import pytest

from tests.tiny_run import make_tiny_run


@pytest.fixture(scope="package")
def tiny_run(tmp_path_factory):
    """One real tiny optimization (Python engine, fetch_box) shared by the export tests."""
    return make_tiny_run(tmp_path_factory.mktemp("exports"))
