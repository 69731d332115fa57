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
Binary mask images (``.png``): the outline of the largest blob, in metres (scikit-image).

Conventions (docs/inputs.md, "Masks"): the image's lower-left corner is the origin, x to the
right, y *up* (image rows go down), one pixel is ``pixel_size`` metres; pixel ``(row, col)``
of an image ``H`` rows high covers the square whose centre is
``((col + 0.5) * pixel_size, (H - row - 0.5) * pixel_size)``. The foreground is the non-zero
pixels of a binary image; any other image (grey levels, colour) is converted to grey in [0, 1]
and thresholded at half, and a note says so. With several blobs (8-connected) the largest by
pixel count is taken, and a note says so. Holes are ignored. The outline is the contour at
level 0.5 between foreground and background pixel centres (``skimage.measure.find_contours``),
simplified at half a pixel.
"""

from __future__ import annotations

from grasp3_core.errors import InputFormatError
import numpy as np
import numpy.typing as npt
import shapely

from ._extra import require

__all__ = ['MASK_EXTENSIONS', 'read_mask']

#: File name endings read as mask images.
MASK_EXTENSIONS = ('.png',)


def _foreground(label: str, image: npt.NDArray, notes: list[str]) -> npt.NDArray[np.bool_]:
    color = require('skimage.color', label, 'mask images')
    img = np.asarray(image)
    if img.ndim == 3 and img.shape[2] == 4:
        img = img[:, :, :3] if img[:, :, 3].min() == img[:, :, 3].max() else img[:, :, 3]
    if img.ndim == 3 and img.shape[2] == 3:
        img = color.rgb2gray(img)
    if img.ndim != 2:
        raise InputFormatError(f'{label}: not a 2-D image (shape '
                               f'{tuple(int(k) for k in np.asarray(image).shape)})')
    values = np.unique(img)
    if len(values) <= 2 and values.min() == 0 or len(values) == 1:
        return img != 0
    top = float(np.iinfo(img.dtype).max) if img.dtype.kind in 'ui' else 1.0
    grey = img.astype(np.float64) / top
    notes.append(f'{label}: not a binary image ({len(values)} levels): thresholded at half '
                 'of the full scale')
    return grey >= 0.5


def read_mask(path: str, pixel_size: float | None) -> tuple[npt.NDArray[np.float64], list[str]]:
    """
    Read the outline of a mask image's largest blob; return ``(vertices, notes)``.

    Parameters
    ----------
    path : str
        A ``.png`` image.
    pixel_size : float or None
        Side of one pixel [m]; required (None: an error saying so).

    Returns
    -------
    vertices : (k, 2) float64 array
        The blob's outline [m], counter-clockwise, origin at the lower-left image corner.
    notes : list of str
        The threshold and largest-blob notes, if any.

    Raises
    ------
    InputFormatError
        No ``pixel_size``, an unreadable image, an empty mask, a blob too small for a polygon.

    """
    if pixel_size is None:
        raise InputFormatError(f'{path}: a mask image needs --pixel-size (metres per pixel)')
    io = require('skimage.io', path, 'mask images')
    measure = require('skimage.measure', path, 'mask images')
    try:
        image = io.imread(path)
    except FileNotFoundError:
        raise InputFormatError(f'{path}: no such file') from None
    except Exception as exc:    # noqa: BLE001 -- imageio raises many kinds on a bad file
        raise InputFormatError(f'{path}: not a readable image ({type(exc).__name__})') \
            from None
    notes: list[str] = []
    mask = _foreground(path, image, notes)
    labels, count = measure.label(mask, connectivity=2, return_num=True)
    if count == 0:
        raise InputFormatError(f'{path}: empty mask (no foreground pixel)')
    sizes = np.bincount(labels.ravel())[1:]
    biggest = int(np.argmax(sizes)) + 1
    if count > 1:
        notes.append(f'{path}: {count} blobs: took the largest ({int(sizes[biggest - 1])} '
                     f'pixels; the next has {int(np.sort(sizes)[-2])})')
    blob = np.pad(labels == biggest, 1)
    contours = measure.find_contours(blob.astype(np.float64), 0.5)
    if not contours:
        raise InputFormatError(f'{path}: the blob has no outline')

    def area(c: npt.NDArray) -> float:
        return 0.5 * abs(float(np.dot(c[:-1, 0], c[1:, 1]) - np.dot(c[1:, 0], c[:-1, 1])))
    outer = max(contours, key=area)
    if area(outer) == 0.0:
        raise InputFormatError(f'{path}: the blob is too thin for a polygon (one pixel wide)')
    height = mask.shape[0]
    rows, cols = outer[:, 0] - 1.0, outer[:, 1] - 1.0     # undo the padding
    xy = np.column_stack([(cols + 0.5) * pixel_size, (height - rows - 0.5) * pixel_size])
    poly = shapely.simplify(shapely.Polygon(xy), 0.5 * pixel_size, preserve_topology=True)
    poly = shapely.geometry.polygon.orient(poly)
    return np.asarray(poly.exterior.coords)[:-1], notes
