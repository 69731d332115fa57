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

The image's lower-left corner is the origin, x to the right, y up, one pixel ``pixel_size``
metres. Blobs are 8-connected (pixels touching at a corner are one blob), and so is the
contour (``find_contours(..., fully_connected='high')``): the outline holds exactly the pixel
centres of the blob it reports. Empty and full masks, blobs touching the border and blobs
under 3 pixels across are refused. Conventions and claims: docs/inputs.md, "Masks".
"""

from __future__ import annotations

from grasp3_core.errors import InputFormatError
import numpy as np
import numpy.typing as npt
import shapely

from ._extra import require
from ..files import bad_file, file_errors, quiet

__all__ = ['MASK_EXTENSIONS', 'MAX_MASK_PIXELS', 'MIN_BLOB_PIXELS', 'SIMPLIFY_PIXELS',
           'read_mask']

#: File name endings read as mask images.
MASK_EXTENSIONS = ('.png',)
#: Pixels.  Largest image read (checked from the header, before decoding): 64 Mpx.
MAX_MASK_PIXELS = 64_000_000
#: Pixels.  A blob must be at least this many pixels wide and high: the outline is exact to
#: half a pixel, so a thinner blob has no width the outline can speak of.
MIN_BLOB_PIXELS = 3
#: Pixels.  Simplification tolerance of the contour: below the 0.35 pixel that separates a
#: diagonal contour from the pixel centres beside it, so no centre changes side.
SIMPLIFY_PIXELS = 0.25


def _foreground(label: str, image: npt.NDArray, notes: list[str]) -> npt.NDArray[np.bool_]:
    """Return the foreground of a binary, grey or colour image (thresholded at half)."""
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


def _image(path: str) -> npt.NDArray:
    """Decode the image, refusing one of more than :data:`MAX_MASK_PIXELS` first."""
    io = require('skimage.io', path, 'mask images')
    try:
        from PIL import Image       # imageio's PNG reader: the size without decoding
        with Image.open(path) as im:
            width, height = im.size
        if width * height > MAX_MASK_PIXELS:
            raise InputFormatError(f'{path}: {width} x {height} pixels, more than the limit of '
                                   f'{MAX_MASK_PIXELS} (downscale the mask)')
    except (ImportError, OSError, ValueError):
        pass        # no PIL or not an image PIL knows: imread below says what is wrong
    try:
        return io.imread(path)
    except FileNotFoundError:
        raise
    except Exception as exc:    # noqa: BLE001 -- imageio raises many kinds on a bad file
        raise bad_file(path, 'not a readable image', type(exc).__name__) from None


def _blob(path: str, mask: npt.NDArray[np.bool_],
          notes: list[str]) -> npt.NDArray[np.bool_]:
    """Return the largest 8-connected blob, checked: not empty, full, on the border, thin."""
    measure = require('skimage.measure', path, 'mask images')
    if mask.all():
        raise InputFormatError(f'{path}: the mask covers the whole image (no background): '
                               'nothing to outline')
    labels, count = measure.label(mask, connectivity=2, return_num=True)
    if count == 0:
        raise InputFormatError(f'{path}: empty mask (no foreground pixel)')
    sizes = np.bincount(labels.ravel())[1:]
    biggest = int(np.argmax(sizes)) + 1
    if count > 1:
        notes.append(f'{path}: {count} blobs: took the largest ({int(sizes[biggest - 1])} '
                     f'pixels; the next has {int(np.sort(sizes)[-2])})')
    blob = labels == biggest
    rows, cols = np.nonzero(blob)
    if rows.min() == 0 or cols.min() == 0 or rows.max() == mask.shape[0] - 1 \
            or cols.max() == mask.shape[1] - 1:
        raise InputFormatError(f'{path}: the blob touches the image border: the part may go on '
                               'beyond the image (crop with a margin of background)')
    high, wide = int(rows.max() - rows.min()) + 1, int(cols.max() - cols.min()) + 1
    if min(high, wide) < MIN_BLOB_PIXELS:
        raise InputFormatError(f'{path}: the blob is {wide} x {high} pixels: too small to '
                               f'outline (at least {MIN_BLOB_PIXELS} pixels wide and high)')
    return blob


def blob_outline(blob: npt.NDArray[np.bool_]) -> shapely.Polygon:
    """
    Return the 8-connected contour at level 0.5 of a blob, in pixel (column, row) units.

    Parameters
    ----------
    blob : (H, W) bool array
        One 8-connected blob, not touching the border.

    Returns
    -------
    shapely.Polygon
        The outer contour through the midpoints between the blob's pixel centres and the
        background's (holes ignored), ``x = column``, ``y = row``: every pixel centre of the
        blob lies inside it, every other centre outside.

    """
    from skimage import measure
    contours = measure.find_contours(blob.astype(np.float64), 0.5, fully_connected='high')
    rings = [shapely.Polygon(c[:, ::-1]) for c in contours if len(c) >= 4]
    return shapely.Polygon(max(rings, key=lambda g: g.area).exterior)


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
        One line naming the file: no ``pixel_size``, an unreadable or too large image, an
        empty or full mask, a blob on the border or under 3 pixels across.

    """
    if pixel_size is None:
        raise InputFormatError(f'{path}: a mask image needs --pixel-size (metres per pixel)')
    notes: list[str] = []
    with file_errors(path, 'mask image'), quiet(path):
        mask = _foreground(path, _image(path), notes)
        blob = _blob(path, mask, notes)
        ring = shapely.simplify(blob_outline(blob), SIMPLIFY_PIXELS, preserve_topology=True)
    cr = np.asarray(ring.exterior.coords)[:-1]
    height = mask.shape[0]
    xy = np.column_stack([(cr[:, 0] + 0.5) * pixel_size, (height - cr[:, 1] - 0.5) * pixel_size])
    poly = shapely.geometry.polygon.orient(shapely.Polygon(xy))
    return np.asarray(poly.exterior.coords)[:-1], notes
