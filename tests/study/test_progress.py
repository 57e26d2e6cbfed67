"""Live progress: a rich bar on a terminal, the same one-line-per-result output elsewhere."""

import io

from hyperplan.study.progress import LiveProgress


class FakeTTY(io.StringIO):
    def isatty(self):
        return True


def test_plain_stream_gets_only_the_lines():
    out = io.StringIO()
    with LiveProgress("optimize", total=10.0, jobs=4, stream=out) as p:
        p.submitted(2)
        p.finished(1.5, "[   1/4] first", incumbent="0.5 RRTConnect")
        p.finished(1.5, "[   2/4] second")
    assert out.getvalue() == "[   1/4] first\n[   2/4] second\n"


def test_terminal_gets_a_bar_with_counts_in_flight_eta_and_incumbent():
    out = FakeTTY()
    with LiveProgress("optimize", total=10.0, jobs=4, stream=out) as p:
        p.submitted(3)
        p.finished(2.5, "[   1/4] first", incumbent="0.5 RRTConnect @ 1s")
    text = out.getvalue()
    assert "[   1/4] first" in text
    assert "optimize" in text and "1/4 done" in text and "2 in flight" in text
    assert "ETA" in text and "best 0.5 RRTConnect @ 1s" in text
    assert "\x1b[" in text          # drawn with terminal control codes
