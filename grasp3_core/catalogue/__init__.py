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
Known parts: the paper's VI.G table lookup, made practical.

Plan each model once, exactly, for every hand; recognise the part and its pose in an
observation; move its grasps there.

:class:`Catalogue` (``build``, ``locate``, ``to_dict``/``from_dict``), :class:`Model`,
:class:`Location`, :class:`Pose`.  Method, score, limits and measurements: docs/catalogue.md.
"""

from .catalogue import Catalogue, FORMAT, FORMAT_VERSION
from .fit import FitScore
from .hands import (check_options, default_options, HAND_NAMES, HandOptions, options_from_dict,
                    options_to_dict)
from .location import Candidate, Location
from .model import build_model, Model
from .pose import IDENTITY, Pose
from .symmetry import symmetry_group

__all__ = ['Candidate', 'Catalogue', 'FORMAT', 'FORMAT_VERSION', 'FitScore', 'HAND_NAMES',
           'HandOptions', 'IDENTITY', 'Location', 'Model', 'Pose', 'build_model',
           'check_options', 'default_options', 'options_from_dict', 'options_to_dict',
           'symmetry_group']
