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
Mask images into ``grasp3 plan``: conventions, accuracy, connectivity, notes and errors.

Masks are rendered here from known polygons (a pixel is foreground when its centre is inside),
drawn at random, or taken from scikit-image's bundled images (text, horse): the outline holds
exactly the pixel centres of the blob it reports, is within 1.2 pixels of the polygon
(Hausdorff), in metres, with the origin at the image's lower-left corner and y up.
"""

from __future__ import annotations

import json

from cli_support import assert_one_error_line
import clouds as cl
from grasp3_cli.formats import read_part
import numpy as np
import pytest
import shapely

skimage_io = pytest.importorskip('skimage.io')

PIXEL = 0.0005     # m


def _render(path, polygons, shape=(300, 400), grey=False):
    """Write a mask: pixel (r, c) is on when its centre lies in one of ``polygons`` [m]."""
    H, W = shape
    rows, cols = np.mgrid[0:H, 0:W]
    x, y = (cols + 0.5) * PIXEL, (H - rows - 0.5) * PIXEL
    on = np.zeros(shape, dtype=bool)
    for V in polygons:
        on |= shapely.contains_xy(shapely.Polygon(V), x, y)
    img = on.astype(np.uint8) * 255
    if grey:
        img = np.where(on, 200, 30).astype(np.uint8)
        img[0, 0] = 128
    skimage_io.imsave(str(path), img, check_contrast=False)


PART = cl.PARTS['hexagon_notch'] + [0.04, 0.03]


def test_mask_outline_is_within_a_pixel_in_metres_with_y_up(tmp_path):
    _render(tmp_path / 'm.png', [PART])
    part = read_part(str(tmp_path / 'm.png'), _args(pixel_size=PIXEL))
    assert cl.hausdorff(PART, part.vertices) <= 1.2 * PIXEL
    assert part.notes == []
    assert shapely.Polygon(part.vertices).exterior.is_ccw


def test_mask_origin_is_the_lower_left_corner(tmp_path):
    # a 10 x 6 pixel block one pixel in from the bottom-left corner of the image
    img = np.zeros((50, 50), dtype=np.uint8)
    img[-7:-1, 1:11] = 255
    skimage_io.imsave(str(tmp_path / 'c.png'), img, check_contrast=False)
    V = read_part(str(tmp_path / 'c.png'), _args(pixel_size=1.0)).vertices
    # the contour runs halfway between the outer pixels' centres and the background's
    assert np.allclose(V.min(axis=0), [1.0, 1.0]) and np.allclose(V.max(axis=0), [11.0, 7.0])


def _centres_inside(V, shape, pixel=1.0):
    """Return which pixel centres (row, col) lie inside polygon V [m], as a bool image."""
    H, W = shape
    rows, cols = np.mgrid[0:H, 0:W]
    x, y = (cols + 0.5) * pixel, (H - rows - 0.5) * pixel
    return shapely.contains_xy(shapely.Polygon(V), x, y)


def _largest_blob(mask):
    """Return the largest 8-connected blob, its holes (4-connected background) filled."""
    from scipy import ndimage
    from skimage import measure
    labels = measure.label(mask, connectivity=2)
    return ndimage.binary_fill_holes(labels == np.argmax(np.bincount(labels.ravel())[1:]) + 1)


@pytest.mark.parametrize('seed', range(12))
def test_the_outline_holds_exactly_the_pixels_of_its_blob(tmp_path, seed):
    # random masks full of diagonal contacts: one connectivity for the blob and its contour
    # (the outline holds the blob and its holes: fingers reach the outer boundary only)
    rng = np.random.default_rng(seed)
    mask = np.zeros((40, 50), dtype=bool)
    mask[2:-2, 2:-2] = rng.random((36, 46)) < 0.55 + 0.03 * (seed % 4)
    skimage_io.imsave(str(tmp_path / 'r.png'), mask.astype(np.uint8) * 255,
                      check_contrast=False)
    V = read_part(str(tmp_path / 'r.png'), _args(pixel_size=1.0)).vertices
    assert np.array_equal(_centres_inside(V, mask.shape), _largest_blob(mask))


def test_a_text_image_blob_is_outlined_whole(tmp_path):
    # skimage's bundled text image: dark letters, thresholded at half, then inverted
    from skimage import data
    letters = data.text() < 128
    letters[:2], letters[-2:], letters[:, :2], letters[:, -2:] = False, False, False, False
    skimage_io.imsave(str(tmp_path / 't.png'), letters.astype(np.uint8) * 255,
                      check_contrast=False)
    part = read_part(str(tmp_path / 't.png'), _args(pixel_size=1.0))
    blob = _largest_blob(letters)
    inside = _centres_inside(part.vertices, letters.shape)
    assert np.array_equal(inside, blob) and blob.sum() > 100


def test_the_horse_silhouette_within_half_a_pixel(tmp_path):
    from skimage import data
    horse = ~data.horse()      # the bundled horse is black on white
    skimage_io.imsave(str(tmp_path / 'h.png'), horse.astype(np.uint8) * 255,
                      check_contrast=False)
    V = read_part(str(tmp_path / 'h.png'), _args(pixel_size=PIXEL)).vertices
    inside = _centres_inside(V, horse.shape, PIXEL)
    assert np.array_equal(inside, _largest_blob(horse))


@pytest.mark.parametrize('name, paint, fragment', [
    ('white.png', lambda m: m.fill(255), 'covers the whole image'),
    ('border.png', lambda m: m.__setitem__((slice(0, 10), slice(5, 15)), 255), 'touches the'),
    ('pixel.png', lambda m: m.__setitem__((10, 10), 255), '1 x 1 pixels: too small'),
    ('row.png', lambda m: m.__setitem__((10, slice(3, 17)), 255), '14 x 1 pixels'),
    ('column.png', lambda m: m.__setitem__((slice(3, 17), slice(9, 11)), 255), '2 x 14'),
])
def test_degenerate_masks_are_one_error_line(tmp_path, cli_in, name, paint, fragment):
    img = np.zeros((20, 20), dtype=np.uint8)
    paint(img)
    skimage_io.imsave(str(tmp_path / name), img, check_contrast=False)
    assert_one_error_line(*cli_in(['plan', str(tmp_path / name), '--pixel-size', '0.001']),
                          name, fragment)


def test_several_blobs_take_the_largest_and_say_so(tmp_path, cli_in):
    small = 0.3 * cl.PARTS['triangle'] + [0.15, 0.11]
    _render(tmp_path / 'two.png', [PART, small])
    status, out, err = cli_in(['plan', str(tmp_path / 'two.png'), '--pixel-size', str(PIXEL),
                               '--json'])
    assert status == 0
    assert '2 blobs: took the largest' in err and err.startswith('grasp3: note:')
    d = json.loads(out)
    assert d['feasible'] and np.asarray(d['contacts'])[:, 0].max() < 0.16


def test_a_grey_image_is_thresholded_at_half_and_says_so(tmp_path):
    _render(tmp_path / 'g.png', [PART], grey=True)
    part = read_part(str(tmp_path / 'g.png'), _args(pixel_size=PIXEL))
    assert any('thresholded at half' in n for n in part.notes)
    assert cl.hausdorff(PART, part.vertices) <= 1.2 * PIXEL


def test_mask_errors(tmp_path, cli_in):
    skimage_io.imsave(str(tmp_path / 'empty.png'), np.zeros((20, 20), np.uint8),
                      check_contrast=False)
    assert_one_error_line(*cli_in(['plan', str(tmp_path / 'empty.png'), '--pixel-size', '1']),
                          'empty.png', 'empty mask')
    assert_one_error_line(*cli_in(['plan', str(tmp_path / 'empty.png')]), 'empty.png',
                          '--pixel-size')
    (tmp_path / 'junk.png').write_bytes(b'not a png')
    assert_one_error_line(*cli_in(['plan', str(tmp_path / 'junk.png'), '--pixel-size', '1']),
                          'junk.png', 'not a readable image')


def _args(**kw):
    import argparse
    base = {'pixel_size': None, 'units': None, 'chord': 1e-4, 'plane': None, 'noise': None,
            'hull': 'concave'}
    base.update(kw)
    return argparse.Namespace(**base)
