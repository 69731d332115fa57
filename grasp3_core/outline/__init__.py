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
Outline extraction: from 3-D points of one object and its support plane to a simple polygon.

>>> import numpy as np
>>> from grasp3_core.outline import extract_outline
>>> square = np.mgrid[0:1:21j, 0:1:21j].reshape(2, -1).T
>>> outline = extract_outline(square, hull='convex')
>>> len(outline.vertices)
4

numpy and shapely only (readers: grasp3_cli, PointCloud2: grasp3_ros); docs/inputs.md.
"""

from .extract import (DEFAULT_MAX_POINTS, extract_outline, MAX_INPUT_POINTS, Outline)
from .support import fit_support_plane, support_plane_from_coefficients, SupportPlane

__all__ = ['DEFAULT_MAX_POINTS', 'MAX_INPUT_POINTS', 'Outline', 'SupportPlane',
           'extract_outline', 'fit_support_plane', 'support_plane_from_coefficients']
