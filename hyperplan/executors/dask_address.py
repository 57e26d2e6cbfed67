"""A Dask scheduler's address checked before a run writes anything.

``tcp://host:8786`` (also ``tls://``, ``ws://``, ``wss://``, or no scheme,
which Dask reads as tcp). A malformed address or a port out of range is
known from the text; a refused or unroutable connection is known within
:data:`PROBE_TIMEOUT` seconds, instead of after Dask's 30 s connect timeout
and after the store was made.
"""

from __future__ import annotations

import socket
from urllib.parse import urlsplit

from ..errors import UserError

SCHEMES = ("tcp", "tls", "ws", "wss")
#: seconds to wait for the scheduler's port to accept a connection
PROBE_TIMEOUT = 5.0


def parse_scheduler(address: str) -> tuple[str, int]:
    """``(host, port)`` of ``address``, or a UserError saying what form is expected."""
    expected = "expected tcp://HOST:PORT (or tls://, ws://, wss://), e.g. tcp://127.0.0.1:8786"
    text = address if "://" in address else f"tcp://{address}"
    try:
        parts = urlsplit(text)
        port = parts.port
    except ValueError as exc:  # a port that is not a number, or out of 0..65535
        raise UserError(f"Dask scheduler {address!r}: {exc}; {expected}") from None
    if parts.scheme not in SCHEMES or not parts.hostname or parts.path not in ("", "/") or parts.query:
        raise UserError(f"Dask scheduler {address!r}: {expected}")
    if port is None or not 1 <= port <= 65535:
        raise UserError(f"Dask scheduler {address!r}: no port in 1..65535; {expected}")
    return parts.hostname, port


def probe_scheduler(address: str, timeout: float = PROBE_TIMEOUT) -> None:
    """A UserError unless something accepts TCP connections at ``address``'s host and port."""
    host, port = parse_scheduler(address)
    try:
        with socket.create_connection((host, port), timeout=timeout):
            pass
    except socket.gaierror as exc:
        raise UserError(f"could not reach the Dask scheduler at {address}: unknown host {host!r} "
                        f"({exc.strerror})") from None
    except (OSError, TimeoutError) as exc:
        reason = "timed out" if isinstance(exc, TimeoutError) else (exc.strerror or str(exc))
        raise UserError(f"could not reach the Dask scheduler at {address}: {reason} "
                        f"(is `dask scheduler` running there?)") from None
