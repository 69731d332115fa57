"""Plain pip install of the pure grasp3 library and CLI (no ROS needed).

``pip install -e .`` gives ``import grasp3_core`` and the ``grasp3`` command.
The ROS 2 package (interfaces, node) is built by CMake instead: see
CMakeLists.txt and scripts/setup.sh.
"""

import re
from pathlib import Path

from setuptools import find_packages, setup

_HERE = Path(__file__).resolve().parent
_VERSION = re.search(r"^__version__ = '([^']+)'",
                     (_HERE / 'grasp3_core' / '_version.py').read_text(), re.M).group(1)

setup(
    name='grasp3',
    version=_VERSION,
    description='Exact optimal three-finger frictionless planar grasps of simple polygons',
    long_description=(_HERE / 'README.md').read_text() if (_HERE / 'README.md').exists() else '',
    long_description_content_type='text/markdown',
    license='BSD-3-Clause',
    packages=find_packages(include=['grasp3_core', 'grasp3_core.*',
                                    'grasp3_ros', 'grasp3_ros.*']),
    package_data={'grasp3_core': ['py.typed']},
    python_requires='>=3.10',
    install_requires=['numpy', 'shapely', 'matplotlib'],
    entry_points={'console_scripts': ['grasp3 = grasp3_core.cli:main']},
    classifiers=[
        'Programming Language :: Python :: 3',
        'Topic :: Scientific/Engineering :: Mathematics',
    ],
)
