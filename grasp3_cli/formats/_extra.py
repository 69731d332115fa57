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
Optional dependencies of the file formats: imported when a file needs them, named when absent.

The readers of PLY, PCD, mask images and DXF use well-kept libraries (plyfile, pypcd4,
scikit-image, ezdxf) that are not needed for JSON, WKT, GeoJSON, ``.npy``, ``.csv``/``.xyz``
or for the node; without them, reading such a file is one error line naming the extra.
"""

from __future__ import annotations

import importlib
from types import ModuleType

from grasp3_core.errors import InputFormatError

__all__ = ['EXTRA', 'require']

#: The pip extra that installs every optional reader (setup.py's ``extras_require``).
EXTRA = 'pip install grasp3-planner[inputs]'


def require(module: str, label: str, what: str) -> ModuleType:
    """
    Import ``module`` or raise InputFormatError naming the file, the package and the extra.

    Parameters
    ----------
    module : str
        Module to import (``'plyfile'``, ``'ezdxf'``, ``'skimage.measure'``, ...).
    label : str
        The file, as the message names it.
    what : str
        What needs it (``'.ply files'``), as the message says it.

    Returns
    -------
    module
        The imported module.

    Raises
    ------
    InputFormatError
        The module is not installed.

    """
    try:
        return importlib.import_module(module)
    except ImportError:
        package = {'skimage': 'scikit-image'}.get(module.split('.')[0], module.split('.')[0])
        raise InputFormatError(f'{label}: reading {what} needs {package}, which is not '
                               f'installed ({EXTRA})') from None
