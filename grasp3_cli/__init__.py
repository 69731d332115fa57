"""The ``grasp3`` command: files in, JSON and pictures out (an application of grasp3_core)."""

from .main import main

__all__ = ['main']
