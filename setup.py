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
Plain pip install of grasp3's Python packages: grasp3_core, grasp3_cli and grasp3_ros.

``pip install -e .`` gives ``import grasp3_core`` and the ``grasp3`` command, which need no ROS.
``grasp3_ros`` is installed too, but it needs rclpy and the package's interfaces (the
``grasp3`` module rosidl generates), which the CMake build provides: see CMakeLists.txt and
scripts/setup.sh. The distribution is named ``grasp3-planner`` so that it does not clash with
the egg-info ``grasp3`` that rosidl installs for the generated interfaces.
"""

from pathlib import Path
import re

from setuptools import find_packages, setup

_HERE = Path(__file__).resolve().parent
_VERSION = re.search(r"^__version__ = '([^']+)'",
                     (_HERE / 'grasp3_core' / '_version.py').read_text(), re.M).group(1)

setup(
    name='grasp3-planner',
    version=_VERSION,
    description='Exact optimal three-finger frictionless planar grasps of simple polygons',
    long_description=(_HERE / 'README.md').read_text() if (_HERE / 'README.md').exists() else '',
    long_description_content_type='text/markdown',
    license='BSD-3-Clause',
    packages=find_packages(include=['grasp3_core', 'grasp3_core.*', 'grasp3_cli', 'grasp3_cli.*',
                                    'grasp3_ros', 'grasp3_ros.*']),
    package_data={'grasp3_core': ['py.typed'], 'grasp3_cli': ['py.typed'],
                  'grasp3_ros': ['py.typed']},
    python_requires='>=3.10',
    install_requires=['numpy', 'shapely', 'matplotlib'],
    # Optional readers (DXF, mask images, PLY, PCD) and batch runs: grasp3-planner[inputs];
    # Dask for catalogues beyond one machine: grasp3-planner[dask]. docs/inputs.md.
    extras_require={'inputs': ['ezdxf', 'scikit-image', 'plyfile', 'pypcd4', 'tqdm'],
                    'dask': ['dask[distributed]']},
    entry_points={'console_scripts': ['grasp3 = grasp3_cli:main']},
    classifiers=[
        'Programming Language :: Python :: 3',
        'Topic :: Scientific/Engineering :: Mathematics',
    ],
)
