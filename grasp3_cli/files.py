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
import gc
import logging
from typing import Iterator
import warnings

from grasp3_core.errors import InputFormatError

__all__ = ['MESSAGE_LIMIT', 'bad_file', 'file_errors', 'quiet']

#: Characters.  A reader's message (file name included) is cut to about this length: a
#: library's own message (a validation dump, a repr) is quoted only as far as it fits.
MESSAGE_LIMIT = 200
#: Characters.  A quoted detail keeps at least this much, however long the file name.
_DETAIL_MIN = 40


def bad_file(path: str, what: str, detail: object = None) -> InputFormatError:
    """
    Return the InputFormatError ``'{path}: {what} ({detail})'``, one line, cut to fit.

    Parameters
    ----------
    path : str
        The file, as the message names it.
    what : str
        What is wrong, in grasp3's words.
    detail : object, optional
        A library's message or an exception (quoted as ``Type: message``), cut so that the
        whole message stays within :data:`MESSAGE_LIMIT` characters.

    Returns
    -------
    InputFormatError
        To be raised by the caller (``raise bad_file(...) from None``).

    """
    head = f'{path}: {what}'
    if detail is None:
        return InputFormatError(head)
    if isinstance(detail, BaseException):
        text = str(detail)
        detail = f'{type(detail).__name__}: {text}' if text else type(detail).__name__
    text = ' '.join(str(detail).replace(f"'{path}'", 'it').replace(path, 'it').split())
    room = max(_DETAIL_MIN, MESSAGE_LIMIT - len(head) - 3)
    if len(text) > room:
        text = text[:room - 3].rstrip() + '...'
    return InputFormatError(f'{head} ({text})')


@contextmanager
def quiet(path: str) -> Iterator[None]:
    """
    Read ``path`` with no warning or library log line reaching standard error.

    Parameters
    ----------
    path : str
        The file, as a message names it.

    Raises
    ------
    InputFormatError
        For a numerical ``RuntimeWarning`` (an overflow, an invalid value): the numbers cannot
        be trusted. Other warnings (deprecations, plugin notices) and log records (ezdxf's)
        are dropped.

    """
    logging.disable(logging.CRITICAL)
    with warnings.catch_warnings():
        warnings.simplefilter('ignore')
        warnings.simplefilter('error', RuntimeWarning)
        try:
            yield
        except RuntimeWarning as exc:
            raise bad_file(path, 'numbers out of range while reading the file', exc) from None
        finally:
            gc.collect()    # a reader's file left open on an error closes here, silently
            logging.disable(logging.NOTSET)


@contextmanager
def file_errors(path: str, kind: str) -> Iterator[None]:
    """
    Turn the OS's and the decoder's errors while reading ``path`` into one-line messages.

    Parameters
    ----------
    path : str
        The file, as the message names it.
    kind : str
        What the file should be (``'polygon file'``, ``'point file'``), for a directory's
        message.

    Raises
    ------
    InputFormatError
        No such file, a directory, permission denied, not UTF-8, too large, other OS errors.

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
    except MemoryError:
        raise InputFormatError(f'{path}: too large to read into memory') from None
    except OSError as exc:
        raise bad_file(path, 'cannot read', exc.strerror or exc) from None
