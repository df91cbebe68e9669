"""Only what pyproject.toml cannot say: a wheel that carries the native library is platform-specific."""
import glob
import os

from setuptools import setup
from setuptools.dist import Distribution

_HERE = os.path.dirname(os.path.abspath(__file__))
_NATIVE = [p for pattern in ("*.so", "*.so.*", "*.dll", "*.dylib") for p in glob.glob(os.path.join(_HERE, "kinematic_joints", pattern))]


class _Distribution(Distribution):
    # A bundled shared library ties the wheel to this platform (linux_x86_64, win_amd64, ...); without
    # one the package is pure Python and finds an installed library at import.
    def has_ext_modules(self):
        return bool(_NATIVE)


setup(distclass=_Distribution)
