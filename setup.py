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
pip install of grasp3's Python packages: grasp3_core, grasp3_cli, grasp3_ros, the compiled kernels.

``pip install .`` (or a wheel) gives ``import grasp3_core`` and the ``grasp3`` command, with no
ROS; the extras ``plot``, ``inputs`` and ``dask`` add matplotlib, the optional readers and Dask.
The kernels (``grasp3_core._kernels``) are built by CMake from src/kernels/CMakeLists.txt
(needs cmake and a C++17 compiler; ``GRASP3_SKIP_KERNELS=1`` skips them: scripts/bootstrap.sh
builds them with the package's own CMake build instead).  ``grasp3_ros`` needs rclpy and the
interfaces rosidl generates (the CMake build).  The distribution is ``grasp3-planner``, apart
from the egg-info ``grasp3`` rosidl installs.  docs/kernels.md.
"""

import os
from pathlib import Path
import re
import shutil
import subprocess
import sys

from setuptools import Extension, find_packages, setup
from setuptools.command.build_ext import build_ext

_HERE = Path(__file__).resolve().parent
_VERSION = re.search(r"^__version__ = '([^']+)'",
                     (_HERE / 'grasp3_core' / '_version.py').read_text(), re.M).group(1)


def _extra(name):
    """
    List the packages of requirements/<name>.txt, at least at their pinned versions.

    (``pip install -c requirements/constraints.txt ".[name]"`` takes exactly the venv's.)
    """
    path = _HERE / 'requirements' / f'{name}.txt'
    lines = (line.split('#')[0].strip() for line in path.read_text().splitlines())
    return [line.replace('==', '>=') for line in lines if line and not line.startswith('-')]


class CMakeBuild(build_ext):
    """Build each extension with CMake (src/kernels/CMakeLists.txt) instead of setuptools."""

    def build_extension(self, ext):
        cmake = shutil.which('cmake')
        if cmake is None:
            raise RuntimeError('building grasp3_core._kernels needs cmake (and a C++17 '
                               'compiler); GRASP3_SKIP_KERNELS=1 installs without them')
        import pybind11
        out = Path(self.get_ext_fullpath(ext.name)).resolve()
        tmp = Path(self.build_temp).resolve() / 'kernels'
        tmp.mkdir(parents=True, exist_ok=True)
        args = [f'-DPython3_EXECUTABLE={sys.executable}',
                f'-Dpybind11_DIR={pybind11.get_cmake_dir()}',
                f'-DGRASP3_KERNELS_OUTPUT_DIR={tmp / "out"}', '-DCMAKE_BUILD_TYPE=Release']
        if shutil.which('ninja'):
            args.append('-GNinja')
        subprocess.run([cmake, '-S', str(_HERE / 'src' / 'kernels'), '-B', str(tmp)] + args,
                       check=True)
        subprocess.run([cmake, '--build', str(tmp), '-j', str(os.cpu_count() or 1)],
                       check=True)
        built = list((tmp / 'out').glob('_kernels*'))
        if len(built) != 1:
            raise RuntimeError(f'CMake built {built}, not one _kernels module')
        out.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], out)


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
    ext_modules=([] if os.environ.get('GRASP3_SKIP_KERNELS') == '1'
                 else [Extension('grasp3_core._kernels', sources=[])]),
    cmdclass={'build_ext': CMakeBuild},
    python_requires='>=3.10',
    # the core and the CLI: numpy and shapely (requirements/node.txt pins them for the venv)
    install_requires=['numpy>=1.24', 'shapely>=2.0'],
    # plot: `--plot`; inputs: DXF, mask images, PLY, PCD readers and progress bars; dask:
    # catalogues beyond one machine (docs/inputs.md)
    extras_require={name: _extra(name) for name in ('plot', 'inputs', 'dask')},
    entry_points={'console_scripts': ['grasp3 = grasp3_cli:main']},
    classifiers=[
        'Programming Language :: Python :: 3',
        'Programming Language :: C++',
        'Topic :: Scientific/Engineering :: Mathematics',
    ],
)
