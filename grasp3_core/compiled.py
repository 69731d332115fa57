# Copyright 2026 grasp3 maintainers
#
# Redistribution and use in source and binary forms, with or without
# modification, are permitted provided that the following conditions are met:
#
#    * Redistributions of source code must retain the above copyright
#      notice, this list of conditions and the following disclaimer.
#
#    * Redistributions in binary form must reproduce the above copyright
#      notice, this list of conditions and the following disclaimer in the
#      documentation and/or other materials provided with the distribution.
#
#    * Neither the name of the grasp3 maintainers nor the names of its
#      contributors may be used to endorse or promote products derived from
#      this software without specific prior written permission.
#
# THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS "AS IS"
# AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT LIMITED TO, THE
# IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS FOR A PARTICULAR PURPOSE
# ARE DISCLAIMED. IN NO EVENT SHALL THE COPYRIGHT HOLDER OR CONTRIBUTORS BE
# LIABLE FOR ANY DIRECT, INDIRECT, INCIDENTAL, SPECIAL, EXEMPLARY, OR
# CONSEQUENTIAL DAMAGES (INCLUDING, BUT NOT LIMITED TO, PROCUREMENT OF
# SUBSTITUTE GOODS OR SERVICES; LOSS OF USE, DATA, OR PROFITS; OR BUSINESS
# INTERRUPTION) HOWEVER CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN
# CONTRACT, STRICT LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE)
# ARISING IN ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
# POSSIBILITY OF SUCH DAMAGE.

"""
The C++ extension of the hot loops (sweep, ties, clearance), loaded on first use.

:func:`kernels` returns :mod:`grasp3_core._kernels`, or None when it is not built; then the
Python references run, and ``logging.getLogger('grasp3_core')`` says so once (docs/kernels.md).
"""

from __future__ import annotations

import importlib
import logging
from typing import Any, Callable

__all__ = ['chosen', 'kernels']

_log = logging.getLogger('grasp3_core')
MODULE = __name__.rsplit('.', 1)[0] + '._kernels'
_module: Any = None
_failed = False


def kernels() -> Any:
    """Import the C++ extension (:mod:`grasp3_core._kernels`); None, logged once, if it fails."""
    global _module, _failed
    if _module is None and not _failed:
        try:
            _module = importlib.import_module(MODULE)
        except ImportError as exc:
            _failed = True
            _log.warning('grasp3: compiled kernels unavailable (%s); using the Python walk '
                         'and references', exc)
    return _module


def chosen(compiled: bool | None, load: Callable[[], Any], what: str) -> Any:
    """
    Return ``load()`` (a compiled kernel, or None without the extension) as a caller asked.

    ``compiled``: None takes it when there, False never (the Python reference runs), True
    requires it (RuntimeError naming ``what`` when the extension is missing).
    """
    native = load() if compiled is not False else None
    if compiled and native is None:
        raise RuntimeError(f'the compiled {what} is unavailable (grasp3_core._kernels did not '
                           'import)')
    return native
