"""hriprox: minimum distances between moving humans and robots for safe human-robot interaction.

The C++ library through numpy: capsule distances, skeletons and forward kinematics, actor
tracking with dynamic radii, the planner's proximity service, scenario replays and the
backends' comparison. Units are SI (metres, seconds, radians); frames: world Z up; poses are
4x4 homogeneous matrices. Batch calls take arrays with one row per item, read float64
C-contiguous input in place and release the GIL.
"""

from pathlib import Path as _Path

from ._hriprox import *  # noqa: F401,F403
from ._hriprox import InputError, _source_models_dir  # noqa: F401

__all__ = [name for name in dir() if not name.startswith("_")]


def models_dir():
    """The models/ folder (gypsy18.yaml, pa10.yaml, sphere sets, scenarios): the installed
    share/hriprox/models when this package is installed, else the source tree's."""
    # Installed as <prefix>/lib/pythonX.Y/site-packages/hriprox.
    installed = _Path(__file__).resolve().parents[4] / "share" / "hriprox" / "models"
    return str(installed) if installed.is_dir() else _source_models_dir


__all__.append("models_dir")

from . import _hriprox as _native  # noqa: E402

if hasattr(_native, "_testing"):  # built with hriprox::testing (HRIPROX_WITH_TESTING)
    from . import testing  # noqa: E402,F401  hriprox.testing.cases: the exact reference cases
