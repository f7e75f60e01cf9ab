"""Capsule and the vectorised distance: against `hriprox distance` (the same routine, 17
digits), every backend, the SIMD kernel, and the input checks."""

import numpy as np
import pytest

import hriprox
from conftest import run_cli, csv_rows


def random_pairs(n, seed):
    """Random capsule pairs with the degenerate classes mixed in: points (spheres), parallel and
    colinear segments, crossing and overlapping capsules."""
    rng = np.random.default_rng(seed)
    a = rng.uniform(-1, 1, (n, 3))
    b = a + rng.normal(0, 0.4, (n, 3))
    c = rng.uniform(-1, 1, (n, 3))
    d = c + rng.normal(0, 0.4, (n, 3))
    ra = rng.uniform(0, 0.3, n)
    rb = rng.uniform(0, 0.3, n)
    k = n // 8
    b[:k] = a[:k]                               # a sphere
    d[k:2 * k] = c[k:2 * k] + (b - a)[k:2 * k]   # parallel
    c[2 * k:3 * k] = a[2 * k:3 * k] + 2.0 * (b - a)[2 * k:3 * k]  # colinear
    d[2 * k:3 * k] = a[2 * k:3 * k] + 3.0 * (b - a)[2 * k:3 * k]
    c[3 * k:4 * k] = 0.5 * (a + b)[3 * k:4 * k]  # the cores meet
    return a, b, ra, c, d, rb


def cli_distances(a, b, ra, c, d, rb, backend="analytic"):
    rows = np.column_stack([a, b, ra, c, d, rb])
    out = run_cli("distance", "--backend", backend, stdin=csv_rows(rows)).stdout.splitlines()
    assert out[0] == "distance,p1x,p1y,p1z,p2x,p2y,p2z"
    return [line.split(",") for line in out[1:]]


def test_distance_equals_the_cli_bit_for_bit():
    pairs = random_pairs(400, 1)
    r = hriprox.distance(*pairs)
    cli = cli_distances(*pairs)
    assert len(cli) == 400
    for i, row in enumerate(cli):
        ours = [r["distance"][i], *r["point_a"][i], *r["point_b"][i]]
        assert [float(x) for x in row] == ours, i  # 17 digits round-trip a double exactly


@pytest.mark.parametrize("backend", [n for n in hriprox.backend_names() if n != "analytic"])
def test_every_backend_equals_its_cli_run(backend):
    pairs = random_pairs(48, 2)
    r = hriprox.distance(*pairs, backend=backend)
    cli = cli_distances(*pairs, backend=backend)
    np.testing.assert_array_equal(np.array([float(row[0]) for row in cli]), r["distance"])
    np.testing.assert_array_equal(np.array([[float(x) for x in row[1:4]] for row in cli]), r["point_a"])
    # Each backend keeps its accuracy contract against the exact routine: exact backends within
    # tolerance, conservative ones never farther (d <= max(d*, 0) + tolerance: an overlap stays one).
    exact = hriprox.distance(*pairs)["distance"]
    contract = hriprox.backend_accuracy(backend)
    a, b, ra, c, d, rb = pairs
    scale = np.max(np.abs(np.hstack([a, b, c, d])), axis=1) + np.maximum(ra, rb)
    tolerance = contract["relative"] * scale + contract["absolute"]
    if contract["kind"] == "exact":
        assert np.all(np.abs(r["distance"] - exact) <= tolerance)
    else:
        assert contract["kind"] == "conservative"
        assert np.all(r["distance"] <= np.maximum(exact, 0) + tolerance)
        assert np.all(r["distance"][exact < 0] <= tolerance[exact < 0]) and np.any(r["distance"] < exact - 1e-6)


def test_witnesses_lie_on_the_surfaces_and_normals_point_from_a_to_b():
    a, b, ra, c, d, rb = random_pairs(256, 3)
    r = hriprox.distance(a, b, ra, c, d, rb)
    sep = r["distance"] > 1e-9
    gap = r["point_b"] - r["point_a"]
    np.testing.assert_allclose(np.linalg.norm(gap[sep], axis=1), r["distance"][sep], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(gap[sep] / r["distance"][sep, None], r["normal"][sep], atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(r["normal"], axis=1), 1.0, atol=1e-12)
    core_a = a + r["s"][:, None] * (b - a)
    np.testing.assert_allclose(np.linalg.norm(r["point_a"] - core_a, axis=1), ra, atol=1e-12)
    assert np.all((r["s"] >= 0) & (r["s"] <= 1) & (r["t"] >= 0) & (r["t"] <= 1))
    # Where the cores meet no direction is defined.
    k = 256 // 8
    assert not r["normal_defined"][3 * k:4 * k].any()


def test_simd_kernel_agrees_with_the_exact_routine():
    pairs = random_pairs(1001, 4)  # not a multiple of the 8 lanes
    fast = hriprox.distance(*pairs, witnesses=False)
    assert list(fast) == ["distance"]
    np.testing.assert_allclose(fast["distance"], hriprox.distance(*pairs)["distance"], rtol=0, atol=1e-14)


def test_one_pair_scalar_radii_and_layouts():
    one = hriprox.distance([0, 0, -5], [0, 0, 5], 5, [0, 25.1, 5], [0, 25.1, 5], 5)
    assert one["distance"].shape == () and one["point_a"].shape == (3,)
    assert one["distance"] == pytest.approx(15.1, abs=1e-12)
    a, b, ra, c, d, rb = random_pairs(64, 5)
    base = hriprox.distance(a, b, ra, c, d, rb)["distance"]
    # Fortran order, strided views, float32 and integer inputs are converted, same answers.
    wide = np.zeros((64, 6))
    wide[:, ::2] = a
    assert not wide[:, ::2].flags.c_contiguous
    np.testing.assert_array_equal(hriprox.distance(wide[:, ::2], np.asfortranarray(b), ra, c, d, rb)["distance"], base)
    np.testing.assert_array_equal(hriprox.distance(a.tolist(), b, list(ra), c, d, rb)["distance"], base)
    ints = hriprox.distance(np.zeros((2, 3), dtype=np.int32), np.ones((2, 3), dtype=np.int64), 0,
                            np.full((2, 3), 3, dtype=np.uint8), np.full((2, 3), 3), 0)["distance"]
    np.testing.assert_allclose(ints, np.sqrt(12.0))


def test_shape_and_dtype_errors_are_clear_value_errors():
    z, r = np.zeros((4, 3)), np.zeros(4)
    with pytest.raises(ValueError, match=r"a: expected shape \(N, 3\) or \(3,\), got \(4, 2\)"):
        hriprox.distance(np.zeros((4, 2)), z, r, z, z, r)
    with pytest.raises(ValueError, match=r"same number of rows, got 4, 4, 5, 4"):
        hriprox.distance(z, z, r, np.zeros((5, 3)), z, r)
    with pytest.raises(ValueError, match=r"rb: expected shape \(4,\) or a scalar, got \(3,\)"):
        hriprox.distance(z, z, r, z, z, np.zeros(3))
    with pytest.raises(ValueError, match=r"c: expected real numbers \(float64\), got dtype complex128"):
        hriprox.distance(z, z, r, z.astype(complex), z, r)
    with pytest.raises(ValueError, match=r"d: expected real numbers .* got dtype <U1"):
        hriprox.distance(z, z, r, z, np.full((4, 3), "x"), r)
    with pytest.raises(ValueError, match="ra: expected an array of real numbers, got None"):
        hriprox.distance(z, z, None, z, z, r)
    with pytest.raises(ValueError, match="witnesses=False: only with backend='analytic'"):
        hriprox.distance(z, z, r, z, z, r, backend="fcl", witnesses=False)


def test_invalid_capsules_raise_input_error_naming_the_row():
    z, r = np.zeros((3, 3)), np.zeros(3)
    bad = z.copy()
    bad[2, 1] = np.nan
    with pytest.raises(hriprox.InputError) as e:
        hriprox.distance(z, z, r, bad, z, r)
    assert e.value.field == "c, d, rb[2]"
    assert "finite" in e.value.expected and e.value.source == "" and e.value.line == 0
    assert isinstance(e.value, ValueError)
    with pytest.raises(hriprox.InputError, match=r"a, b, ra\[1\]"):
        hriprox.distance(z, z, [0, -1, 0], z, z, r)
    with pytest.raises(hriprox.InputError, match="unknown|one of"):
        hriprox.distance(z, z, r, z, z, r, backend="no_such_backend")


def test_capsule():
    c = hriprox.Capsule([0, 0, 0], [0, 0, 2], 0.5)
    np.testing.assert_array_equal(c.b, [0, 0, 2])
    assert c.radius == 0.5 and c.length == 2.0
    assert c.volume == pytest.approx(np.pi * 0.25 * 2 + 4 / 3 * np.pi * 0.125, rel=1e-15)
    assert "radius=0.5" in repr(c)
    with pytest.raises(hriprox.InputError, match="radius >= 0"):
        hriprox.Capsule([0, 0, 0], [0, 0, 1], -1)
    with pytest.raises(ValueError, match=r"b: expected 3 coordinates \(shape \(3,\)\), got \(2,\)"):
        hriprox.Capsule([0, 0, 0], [0, 1], 1)


def inside(capsule, points, radii=0.0):
    """How far the balls (centres `points`, radii `radii`) reach outside the capsule (m; <= 0
    when every ball is inside): a centre's signed distance to the capsule plus its radius."""
    n = len(points)
    d = hriprox.distance(points, points, np.zeros(n), np.tile(capsule.a, (n, 1)), np.tile(capsule.b, (n, 1)),
                         capsule.radius)["distance"]
    return float(np.max(d + np.asarray(radii)))


def test_fit_capsule_of_points_on_a_sphere_is_the_sphere():
    k = np.arange(400) + 0.5
    polar, azimuth = np.arccos(1 - 2 * k / 400), np.pi * (1 + 5 ** 0.5) * k
    centre, radius = np.array([1.0, -2.0, 0.5]), 0.3
    points = centre + radius * np.stack([np.cos(azimuth) * np.sin(polar), np.sin(azimuth) * np.sin(polar),
                                         np.cos(polar)], axis=1)
    c = hriprox.fit_capsule(points)
    assert inside(c, points) <= 1e-12
    sphere = 4.0 / 3.0 * np.pi * radius ** 3
    assert c.volume <= sphere * (1 + 1e-9)      # never worse than the enclosing sphere (to rounding)
    assert c.volume >= sphere * (1 - 1e-2)      # and 400 points spread evenly leave little room


def test_fit_capsule_finds_a_tilted_rod_and_holds_balls():
    rng = np.random.default_rng(3)
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    side = np.cross(axis, [1.0, 0.0, 0.0])
    side /= np.linalg.norm(side)
    up = np.cross(axis, side)
    angles = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    rim = 0.04 * (np.outer(np.cos(angles), side) + np.outer(np.sin(angles), up))
    base = np.array([0.2, 0.1, -0.3])
    points = np.concatenate([base + rim + t * axis for t in np.linspace(0.0, 0.8, 9)])
    c = hriprox.fit_capsule(points)
    assert inside(c, points) <= 1e-12
    direction = (c.b - c.a) / np.linalg.norm(c.b - c.a)
    assert abs(abs(direction @ axis) - 1.0) < 1e-6   # the rod's own axis
    assert c.radius < 0.041                          # the rim, not a sphere around the rod
    radii = np.full(len(points), 0.01)
    fat = hriprox.fit_capsule(points, radii)
    assert inside(fat, points, radii) <= 1e-12
    assert fat.radius > c.radius
    one = hriprox.fit_capsule(np.array([[1.0, 2.0, 3.0]]), 0.25)  # a ball fits itself
    np.testing.assert_allclose(one.a, [1.0, 2.0, 3.0], atol=1e-12)
    assert abs(one.radius - 0.25) < 1e-12 and one.length < 1e-12


def test_fit_capsule_errors():
    with pytest.raises(hriprox.InputError):
        hriprox.fit_capsule(np.zeros((0, 3)))
    with pytest.raises(hriprox.InputError):
        hriprox.fit_capsule(np.array([[0.0, np.nan, 0.0]]))
    with pytest.raises(hriprox.InputError):
        hriprox.fit_capsule(np.zeros((2, 3)), -1.0)
    with pytest.raises(ValueError, match="points"):
        hriprox.fit_capsule(np.zeros((4, 2)))
