"""The suite's drivers (benchmarks/optsuite/drivers.py): seeds of the optimizer and of the problem's noise; cache keys."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))

from optsuite.drivers import OURS_ONLY, code_digest, digest_files, run_ours  # noqa: E402
from optsuite.problems import make_synthetic  # noqa: E402

SETTINGS = {"min_budget": 1.0, "max_budget": 9.0, "eta": 3, "iterations": 2}


def run(seed, noise_seed=None):
    return run_ours("hyperband", make_synthetic("cond3-quiet", 0), seed, SETTINGS, {"confirm": 1},
                    noise_seed=noise_seed)


def test_the_noise_seed_defaults_to_the_optimizer_seed():
    assert run(3) == run(3, noise_seed=3)


def test_the_noise_seed_moves_only_the_noise():
    other_noise, base = run(3, noise_seed=4), run(3)
    # the new configurations (first rungs) are the optimizer's draws; the losses are the noise's
    assert [e[0] for e in other_noise if e[1] == 1.0] == [e[0] for e in base if e[1] == 1.0]
    assert [e[3] for e in other_noise] != [e[3] for e in base]


def test_another_optimizer_seed_on_the_same_noise_stream_draws_other_configurations():
    assert [e[0] for e in run(5, noise_seed=3)] != [e[0] for e in run(3)]


def test_the_peers_cache_key_leaves_out_our_bohb_but_not_what_they_share():
    ours = {p.name for p in digest_files()}
    peers = {p.name for p in digest_files(peer=True)}
    assert OURS_ONLY <= ours and not OURS_ONLY & peers
    # the schedule, the incumbent rule, the space and the suite's own code decide a peer's result too
    assert {"hyperband.py", "incumbent.py", "space.py", "peers.py", "drivers.py", "tabular.py"} <= peers
    assert code_digest() != code_digest(peer=True)
