"""hriprox.testing: exact reference cases for testing distance code (hriprox::testing).

cases(...) returns the rows `hriprox cases` writes, as arrays laid out for hriprox.distance:
capsule pairs of the classes that break distance code at scales from 1e-6 to 1e3 m, each with
its signed distance computed exactly in rational arithmetic (GMP) and rounded once to double.
Errors are measured in units of scene_scale(...) (what `hriprox distance --check` reports).
"""

import numpy as _np

try:
    from ._hriprox import _testing as _native
except ImportError as _e:  # pragma: no cover - only in builds with HRIPROX_WITH_TESTING=OFF
    raise ImportError("hriprox.testing: this hriprox was built without hriprox::testing "
                      "(HRIPROX_WITH_TESTING=OFF)") from _e

cases = _native.cases
case_classes = _native.case_classes


def scene_scale(c):
    """The scale each case's error is measured in, (N,): the largest |coordinate|, radius or
    core length of the two capsules (hriprox::testing::sceneScale). c: a dict from cases()."""
    coords = _np.abs(_np.hstack([c["a"], c["b"], c["c"], c["d"]])).max(axis=1)
    lengths = _np.maximum(_np.linalg.norm(c["b"] - c["a"], axis=1), _np.linalg.norm(c["d"] - c["c"], axis=1))
    return _np.maximum.reduce([coords, c["ra"], c["rb"], lengths])


__all__ = ["cases", "case_classes", "scene_scale"]
