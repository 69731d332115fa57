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


"""Reading a file named on the command line: every failure one InputFormatError naming it."""

from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

from grasp3_core.errors import InputFormatError

__all__ = ['file_errors']


@contextmanager
def file_errors(path: str, kind: str) -> Iterator[None]:
    """
    Turn the OS's and the decoder's errors while reading ``path`` into one-line messages.

    ``kind`` names what the file should be (``'polygon file'``, ``'point file'``), as the
    message for a directory says it.

    """
    try:
        yield
    except FileNotFoundError:
        raise InputFormatError(f'{path}: no such file') from None
    except IsADirectoryError:
        raise InputFormatError(f'{path}: is a directory, not a {kind}') from None
    except PermissionError:
        raise InputFormatError(f'{path}: permission denied') from None
    except UnicodeDecodeError as exc:
        raise InputFormatError(f'{path}: not UTF-8 text (byte {exc.start})') from None
    except OSError as exc:
        raise InputFormatError(f'{path}: cannot read ({exc.strerror or exc})') from None
