"""Only what pyproject.toml cannot say: a wheel that carries the native library is platform-specific."""
import glob
import os

from setuptools import setup
from setuptools.dist import Distribution
from wheel.bdist_wheel import bdist_wheel

_HERE = os.path.dirname(os.path.abspath(__file__))
_NATIVE = [p for pattern in ("*.so", "*.so.*", "*.dll", "*.dylib") for p in glob.glob(os.path.join(_HERE, "kinematic_joints", pattern))]


class _Distribution(Distribution):
    # A bundled shared library ties the wheel to this platform (linux_x86_64, win_amd64, ...); without
    # one the package is pure Python and finds an installed library at import.
    def has_ext_modules(self):
        return bool(_NATIVE)


class _Wheel(bdist_wheel):
    # The binding is ctypes: no extension module, so any Python 3 with any ABI loads the library.
    # KJ_WHEEL_PLATFORM names the platform of a library built for another machine (scripts/pack-python.sh).
    def get_tag(self):
        python, abi, platform = super().get_tag()
        if not _NATIVE:
            return python, abi, platform
        return "py3", "none", os.environ.get("KJ_WHEEL_PLATFORM") or platform


setup(distclass=_Distribution, cmdclass={"bdist_wheel": _Wheel})
