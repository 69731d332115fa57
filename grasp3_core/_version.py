"""The package version (kept equal to package.xml's <version>)."""

__version__ = '0.1.0'
