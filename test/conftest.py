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
Shared test set-up: this folder (with the polygon generators) is on ``sys.path``.

``--shuffle SEED`` runs the tests in a seeded random order: the modules in a shuffled order
and the tests of each module shuffled among themselves (a module's node is still started
once), the same order in every pytest-xdist worker. Any seed must pass: no test may rely on
another having run before it.

Without it the modules that take longest run first (:data:`LONGEST`, longest first; then the
others in their collection order): pytest-xdist hands out a module at a time in this order, so
the two workers of ``scripts/test.sh`` end within a short module of each other instead of one
running a long module alone at the end.
"""

import random

#: Seconds of the modules of at least 10 s in a fresh clone's run (quiet 2-core machine, two
#: workers; mypy without its cache): only their order matters.
LONGEST = {
    'test/core/test_sweep.py': 94, 'test/core/test_outline.py': 52, 'test/test_mypy.py': 44,
    'test/test_install.py': 37, 'test/test_flake8.py': 24, 'test/core/test_runner.py': 21,
    'test/cli/test_formats_dxf.py': 18, 'test/core/test_friction.py': 18,
    'test/cli/test_formats.py': 17, 'test/ros/test_ros_managed.py': 17,
    'test/ros/test_ros_fuzz.py': 17, 'test/cli/test_batch.py': 16,
    'test/ros/test_ros_params.py': 16, 'test/cli/test_formats_bad.py': 15,
    'test/ros/test_ros_lifecycle.py': 14, 'test/ros/test_ros_gripper.py': 13,
    'test/ros/test_ros_shutdown.py': 13, 'test/ros/test_ros2_cli.py': 12,
    'test/ros/test_ros_bounded.py': 12, 'test/ros/test_ros_cloud.py': 11,
    'test/core/test_split.py': 11, 'test/ros/test_ros_startup.py': 11,
    'test/core/test_centered.py': 10, 'test/ros/test_ros_fuzz_tasks.py': 10,
    'test/cli/test_cli_robust.py': 10, 'test/cli/test_cli_catalogue.py': 10,
    'test/core/test_clearance_kernel.py': 17, 'test/core/test_grippers_bounds.py': 17,
    'test/ros/test_ros_split.py': 13, 'test/core/test_grippers_peaks.py': 10,
}


def pytest_addoption(parser):
    """Add ``--shuffle SEED``."""
    parser.addoption('--shuffle', type=int, default=None, metavar='SEED',
                     help='run the tests in a random order drawn from SEED (modules shuffled, '
                          'and the tests within each)')


def pytest_configure(config):
    """Keep this order under ``-n N --dist loadfile`` (pytest-xdist would sort by test count)."""
    if hasattr(config.option, 'loadscopereorder'):
        config.option.loadscopereorder = False


def pytest_report_header(config):
    """Say the seed, so that a failing order can be run again."""
    seed = config.getoption('--shuffle')
    return None if seed is None else f'test order shuffled: --shuffle {seed}'


def pytest_collection_modifyitems(config, items):
    """Shuffle the modules and their tests with the ``--shuffle`` seed, else longest first."""
    seed = config.getoption('--shuffle')
    if seed is None:
        root = config.rootpath
        items.sort(key=lambda item: -LONGEST.get(item.path.relative_to(root).as_posix(), 0)
                   if item.path.is_relative_to(root) else 0)     # stable: the rest in order
        return
    rng = random.Random(seed)
    modules: dict = {}
    for item in items:
        modules.setdefault(item.nodeid.split('::')[0], []).append(item)
    order = sorted(modules)
    rng.shuffle(order)
    items[:] = []
    for name in order:
        tests = modules[name]
        rng.shuffle(tests)
        items.extend(tests)
