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

"""Known parts of the locate_part tests: a small catalogue built in-process, observations."""

import math

import numpy as np
import parts

#: Hands planned for the test catalogue (the fingers and fixture hands are the core's tests').
HANDS = ('three-finger', 'parallel')


def models() -> dict[str, np.ndarray]:
    """
    Return the models: a mirror pair, a near-duplicate pair (one 5 mm notch) and a square.

    Metres, about 0.04-0.1 m across (test/parts.py, seeded).
    """
    rng = np.random.default_rng(5)    # a seed whose parallel-jaw plans take ~2 s in all
    plate = parts.plate(rng)
    out = {'bracket': plate, 'bracket_mirror': parts.mirror(plate), 'tab': parts.plate(rng),
           'square': parts.SYMMETRIC['D4'][0]}
    out['tab_notched'] = parts.add_notch(out['tab'], rng, 0.005, 0.005)
    return out


def build(path) -> object:
    """Build the catalogue of :func:`models` for :data:`HANDS`, write it to ``path``; return it."""
    import json

    from grasp3_core import Catalogue
    from grasp3_core.catalogue import default_options
    catalogue = Catalogue.build(models(), {h: default_options(h) for h in HANDS})
    path.write_text(json.dumps(catalogue.to_dict()))
    return catalogue


def observed(name: str, x: float, y: float, theta: float, *, noise: float = 0.0,
             seed: int = 3) -> np.ndarray:
    """Return model ``name`` seen at ``(x, y, theta)``: sampled every 1 mm, Gaussian noise."""
    rng = np.random.default_rng(seed)
    V = parts.noisy_outline(models()[name], rng, noise=noise) if noise else models()[name]
    return parts.move(V, x, y, theta)


def angle_error(a: float, b: float) -> float:
    """Return |a - b| wrapped into [0, pi] [rad]."""
    return abs(math.remainder(a - b, 2.0 * math.pi))
