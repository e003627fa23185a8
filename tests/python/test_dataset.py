"""graspq.dataset against a real 2-process Dask LocalCluster: no mocks.

Every test compares the Parquet output with direct `score_batch` calls, value for value (bit for
bit: `array_equal`, NaN equal to NaN), and checks that each grasp is present exactly once.
The datasets are small (tens to a few hundred grasps per object) so the file runs in about a
minute on 2 cores; `tol=1e-3` where the test is not about the default certificate.
"""

import json
import os
import pathlib
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

pytest.importorskip("distributed")
pytest.importorskip("pyarrow")

import pyarrow.compute as pc  # noqa: E402
import pyarrow.parquet as pq  # noqa: E402
from distributed import Client, LocalCluster  # noqa: E402

import graspq as gq  # noqa: E402
from graspq import dataset as gd  # noqa: E402
from graspq.dataset import cache, measures  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
OBJECTS = ROOT / "examples" / "objects"
BUILTIN = list(gd.BUILTIN)
TOL = 1e-3


@pytest.fixture(scope="module")
def client():
    cluster = LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0",
        env={"RAYON_NUM_THREADS": "1"}, silence_logs=40,
    )
    with Client(cluster) as c:
        yield c
    cluster.close()


def sampled(mesh_file, count, seed, m=4):
    mesh = gq.Mesh.load(OBJECTS / mesh_file)
    p, n = mesh.sample_contacts(m * count, seed=seed)
    return p.reshape(count, m, 3), n.reshape(count, m, 3)


def antipodal(mesh_file, count, seed):
    mesh = gq.Mesh.load(OBJECTS / mesh_file)
    p, n = mesh.sample_antipodal(2 * count, 0.5, seed=seed)
    g = len(p) // 2
    return p[: 2 * g].reshape(g, 4, 3), n[: 2 * g].reshape(g, 4, 3)


def write_dataset(folder, objects, **settings):
    """objects: name -> (mesh file, arrays dict); writes the npz files and the manifest."""
    folder.mkdir(parents=True, exist_ok=True)
    entries = []
    for name, (mesh, arrays) in objects.items():
        np.savez(folder / f"{name}.npz", **arrays)
        entries.append({"name": name, "mesh": str(OBJECTS / mesh) if mesh else "missing.obj", "grasps": f"{name}.npz"})
    doc = {"contact": "pcwf", "mu": 0.5, "mu_s": None, **settings, "objects": entries}
    (folder / "manifest.json").write_text(json.dumps(doc))
    return folder / "manifest.json"


def small_dataset(folder, count=60):
    """Three objects: cuboid and mug sampled grasps (the mug with per-grasp mu), hammer antipodal."""
    p1, n1 = sampled("cuboid.obj", count, 1)
    p2, n2 = sampled("mug.obj", count, 2)
    mu2 = np.where(np.arange(count) % 3 == 0, 0.3, 0.7)
    p3, n3 = antipodal("zq_hammer.obj", count // 2, 3)
    return write_dataset(folder, {
        "cuboid": ("cuboid.obj", {"points": p1, "normals": n1}),
        "mug": ("mug.obj", {"points": p2, "normals": n2, "mu": mu2}),
        "hammer": ("zq_hammer.obj", {"points": p3, "normals": n3}),
        "cuboid_again": ("cuboid.obj", {"points": p1[: count // 3], "normals": n1[: count // 3]}),
    })


def direct(manifest, name, tol=TOL):
    """score_batch on the whole object, one call per distinct mu: the single-machine values."""
    doc = json.loads(pathlib.Path(manifest).read_text())
    entry = next(o for o in doc["objects"] if o["name"] == name)
    mesh = gq.Mesh.load(pathlib.Path(manifest).parent / entry["mesh"])
    a = np.load(pathlib.Path(manifest).parent / entry["grasps"])
    b = a["points"].shape[0]
    mu = a["mu"] if "mu" in a.files else np.full(b, doc["mu"])
    out = {c: np.empty(b, dtype=bool if c == "force_closure" else float) for c in BUILTIN}
    for value in np.unique(mu):
        rows = np.flatnonzero(mu == value)
        s = gq.score_batch(mesh, a["points"][rows], a["normals"][rows], mu=float(value), tol=tol)
        for c in BUILTIN:
            out[c][rows] = getattr(s, c)
    return out


def object_rows(out, name):
    t = pq.read_table(out)
    return t.filter(pc.equal(t["object"], name)).sort_by("grasp")


def assert_object_equals_direct(out, manifest, name, tol=TOL):
    ref = direct(manifest, name, tol)
    rows = object_rows(out, name)
    b = len(ref["w1"])
    assert rows["grasp"].to_numpy().tolist() == list(range(b)), f"{name}: each grasp exactly once"
    for c in BUILTIN:
        got = rows[c].to_numpy()
        assert np.array_equal(got, ref[c], equal_nan=c != "force_closure"), f"{name}.{c} differs from score_batch"


def chunk_files(out):
    return sorted(p for p in pathlib.Path(out).glob("*/part-*.parquet"))


def test_values_equal_score_batch_each_grasp_once_mesh_loaded_once_per_worker(client, tmp_path):
    manifest = small_dataset(tmp_path / "data")
    client.run(cache.clear)
    out = tmp_path / "out"
    s = gd.score_dataset(manifest, out, client=client, tol=TOL, chunk=12, progress=False)
    assert s.ok and s.failed == 0 and s.skipped == 0, str(s)
    assert s.objects == 4 and s.grasps == 60 + 60 + 30 + 20
    assert s.chunks == 5 + 5 + 3 + 2 == s.written == len(chunk_files(out))
    assert s.scored == s.grasps
    t = pq.read_table(out)
    assert t.column_names == ["object", "grasp", *BUILTIN]
    assert t.num_rows == s.grasps
    keys = list(zip(t["object"].to_pylist(), t["grasp"].to_pylist()))
    assert len(set(keys)) == len(keys) == s.grasps
    for name in ("cuboid", "mug", "hammer", "cuboid_again"):
        assert_object_equals_direct(out, manifest, name)
    # each mesh read at most once per worker process (cuboid.obj serves two objects, 7 chunks)
    loads = client.run(cache.loads)
    assert len(loads) == 2
    for per_worker in loads.values():
        meshes = {k: v for k, v in per_worker.items() if k.endswith(".obj")}
        assert meshes and all(v == 1 for v in meshes.values()), per_worker
    assert sum(v.get(str(OBJECTS / "cuboid.obj"), 0) for v in loads.values()) <= 2
    # the errors table exists and is empty; the run record names the chunk size
    assert pq.read_table(out / "_errors.parquet").num_rows == 0
    assert json.loads((out / "_run.json").read_text())["chunk"] == 12


def test_rerun_writes_nothing_and_resumes_a_partial_run(client, tmp_path):
    manifest = small_dataset(tmp_path / "data", count=45)
    out = tmp_path / "out"
    first = gd.score_dataset(manifest, out, client=client, tol=TOL, chunk=9, progress=False)
    files = chunk_files(out)
    assert first.ok and first.written == first.chunks == len(files) > 10
    stamps = {p: p.stat().st_mtime_ns for p in files}
    before = pq.read_table(out).sort_by([("object", "ascending"), ("grasp", "ascending")])

    again = gd.score_dataset(manifest, out, client=client, tol=TOL, progress=False)  # chunk from _run.json
    assert (again.written, again.skipped, again.failed, again.scored) == (0, first.chunks, 0, 0)
    assert {p: p.stat().st_mtime_ns for p in chunk_files(out)} == stamps
    assert again.seconds < 0.5 * first.seconds, (again.seconds, first.seconds)

    # a killed run: two chunks missing, a temporary file left by a dead writer
    lost = pq.read_metadata(files[1]).num_rows + pq.read_metadata(files[-1]).num_rows
    files[1].unlink()
    files[-1].unlink()
    (files[0].parent / ".tmp-part-000000000000-000000000009.parquet.dead").write_bytes(b"partial")
    resumed = gd.score_dataset(manifest, out, client=client, tol=TOL, progress=False)
    assert (resumed.written, resumed.skipped, resumed.scored) == (2, first.chunks - 2, lost)
    assert not list(out.glob("*/.tmp-*"))
    after = pq.read_table(out).sort_by([("object", "ascending"), ("grasp", "ascending")])
    assert after.equals(before)

    # other settings or another chunk size on the same folder are refused, nothing written
    with pytest.raises(ValueError, match="tol"):
        gd.score_dataset(manifest, out, client=client, tol=1e-4, progress=False)
    with pytest.raises(ValueError, match="chunks of 9"):
        gd.score_dataset(manifest, out, client=client, tol=TOL, chunk=10, progress=False)
    with pytest.raises(ValueError, match="measures"):
        gd.score_dataset(manifest, out, client=client, tol=TOL, measures=["w1"], progress=False)
    assert len(chunk_files(out)) == first.chunks


def test_a_worker_killed_mid_run_loses_nothing_and_duplicates_nothing(client, tmp_path):
    # antipodal force-closure grasps at the default tol: ~10 ms each, chunks of 6 -> ~60 chunks
    p, n = antipodal("mug.obj", 180, 11)
    p2, n2 = antipodal("cuboid.obj", 180, 12)
    manifest = write_dataset(tmp_path / "data", {
        "mug": ("mug.obj", {"points": p, "normals": n}),
        "cuboid": ("cuboid.obj", {"points": p2, "normals": n2}),
    })
    out = tmp_path / "out"
    total = -(-len(p) // 6) + -(-len(p2) // 6)
    pids = client.run(os.getpid)
    victim = sorted(pids.values())[0]
    seen = {}

    def kill_when_running():
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            done = len(chunk_files(out)) if out.exists() else 0
            if done >= 4:
                seen["at_kill"] = done
                os.kill(victim, signal.SIGKILL)
                return
            time.sleep(0.005)

    killer = threading.Thread(target=kill_when_running)
    killer.start()
    s = gd.score_dataset(manifest, out, client=client, chunk=6, progress=False)
    killer.join()
    assert "at_kill" in seen and seen["at_kill"] < total, (seen, total)  # the kill landed mid-run
    client.wait_for_workers(2, timeout=60)
    assert victim not in client.run(os.getpid).values()  # the nanny started a new process
    assert s.ok and s.failed == 0 and s.chunks == total == len(chunk_files(out)), str(s)
    assert s.written + s.skipped == total
    for name in ("mug", "cuboid"):
        assert_object_equals_direct(out, manifest, name, tol=None)
    assert pq.read_table(out).num_rows == len(p) + len(p2)


def test_broken_objects_are_reported_by_name_while_the_others_complete(client, tmp_path):
    data = tmp_path / "data"
    data.mkdir()
    (data / "broken.obj").write_text("this is not a mesh\n")
    p, n = sampled("cuboid.obj", 30, 5)
    nan_p = p.copy()
    nan_p[17, 2, 1] = np.nan  # chunk 1 (chunk=10), its grasp 7
    manifest = write_dataset(data, {
        "good": ("cuboid.obj", {"points": p, "normals": n}),
        "bad_mesh": (str(data / "broken.obj"), {"points": p, "normals": n}),
        "bad_shape": ("cuboid.obj", {"points": p, "normals": n[:, :3]}),
        "no_mesh": (None, {"points": p, "normals": n}),
        "one_bad_grasp": ("cuboid.obj", {"points": nan_p, "normals": n}),
    })
    doc = json.loads(manifest.read_text())
    doc["objects"].append({"name": "no_npz", "mesh": str(OBJECTS / "cuboid.obj"), "grasps": "absent.npz"})
    doc["objects"].append({"name": "no_paths"})
    manifest.write_text(json.dumps(doc))
    out = tmp_path / "out"
    s = gd.score_dataset(manifest, out, client=client, tol=TOL, chunk=10, progress=False)
    assert not s.ok
    assert set(s.failed_objects) == {"bad_mesh", "bad_shape", "no_mesh", "one_bad_grasp", "no_npz", "no_paths"}
    text = str(s)
    for name in s.failed_objects:
        assert f"  {name}: " in text
    errors = pq.read_table(out / "_errors.parquet").to_pylist()
    stages = {(e["object"], e["stage"]) for e in errors}
    assert stages == {("bad_mesh", "mesh"), ("bad_shape", "arrays"), ("no_mesh", "mesh"),
                      ("one_bad_grasp", "score"), ("no_npz", "arrays"), ("no_paths", "manifest")}
    assert sum(e["object"] == "bad_mesh" for e in errors) == 3  # one row per chunk, no file
    assert s.failed == 3
    assert not list((out / "bad_mesh").glob("part-*"))
    bad = next(e for e in errors if e["object"] == "one_bad_grasp")
    assert bad["grasp"] == 17 and bad["error"] == "NonFiniteError"
    # named by its index in the object's arrays, not within its chunk
    assert bad["message"] == "points[17, 2, 1] is not finite (got NaN)"
    # the good object is complete; the one bad grasp has null measures, its neighbours values
    assert_object_equals_direct(out, manifest, "good")
    rows = object_rows(out, "one_bad_grasp")
    assert rows["grasp"].to_pylist() == list(range(30))
    assert all(rows[c][17].as_py() is None for c in BUILTIN)
    ok = np.delete(np.arange(30), 17)
    ref = gq.score_batch(gq.Mesh.load(OBJECTS / "cuboid.obj"), p[ok], n[ok], mu=0.5, tol=TOL)
    for c in BUILTIN:
        got = np.delete(rows[c].to_numpy(zero_copy_only=False), 17).astype(getattr(ref, c).dtype)
        assert np.array_equal(got, getattr(ref, c), equal_nan=True), c
    # a rerun retries the failed chunks (still failing) and still reports the written grasp error
    again = gd.score_dataset(manifest, out, client=client, tol=TOL, progress=False)
    assert again.written == 0 and again.failed == 3
    assert {(e.object, e.stage) for e in again.errors} == stages


def _mean_mu_and_contacts(obj, points, normals, mu, options):
    """A measure function of the registry's form (module level: the workers import it)."""
    if np.any(points[:, 0, 0] > 35.0):
        raise ValueError("points beyond x = 35")
    return {"contacts": np.full(len(points), points.shape[1], dtype=np.int64), "mu_used": mu.copy()}


def test_registered_measures_are_computed_on_the_workers(client, tmp_path):
    gd.register_measure({"contacts": "int64", "mu_used": "float64"}, _mean_mu_and_contacts)
    try:
        with pytest.raises(ValueError, match="already registered"):
            gd.register_measure({"contacts": "int64"}, _mean_mu_and_contacts)
        p, n = sampled("cuboid.obj", 40, 9)
        mu = np.linspace(0.2, 0.9, 40)
        manifest = write_dataset(tmp_path / "data", {"c": ("cuboid.obj", {"points": p, "normals": n, "mu": mu})})
        out = tmp_path / "out"
        s = gd.score_dataset(manifest, out, client=client, measures=["w1", "contacts", "mu_used"], tol=TOL,
                             chunk=16, progress=False)
        t = object_rows(out, "c")
        assert t.column_names == ["object", "grasp", "w1", "contacts", "mu_used"]
        far = p[:, 0, 0] > 35.0
        assert {e.grasp for e in s.errors} == set(np.flatnonzero(far).tolist())
        assert all(e.measures == "contacts,mu_used" for e in s.errors)
        got_mu = t["mu_used"].to_numpy(zero_copy_only=False)
        assert np.array_equal(got_mu[~far], mu[~far]) and np.isnan(got_mu[far]).all()
        ref = np.array([gq.score_batch(gq.Mesh.load(OBJECTS / "cuboid.obj"), p[g:g + 1], n[g:g + 1], mu=mu[g],
                                       tol=TOL).w1[0] for g in range(40)])
        assert np.array_equal(t["w1"].to_numpy(), ref)  # the built-in column is not touched by the error
    finally:
        for name in ("contacts", "mu_used"):
            measures._REGISTRY.pop(name, None)
    with pytest.raises(ValueError, match="unknown measures"):
        gd.score_dataset(manifest, tmp_path / "out2", client=client, measures=["no_such_measure"])


def _reach_with_row_errors(obj, points, normals, mu, options):
    """A measure that reports the rows it cannot score instead of raising (ROW_ERRORS)."""
    far = np.flatnonzero(points[:, 0, 0] > 35.0)
    reach = np.abs(points[:, :, 0]).max(axis=1)
    reach[far] = np.nan
    return {"reach": reach, measures.ROW_ERRORS: [(int(g), gq.OutOfRangeError(f"points[{g}, 0] is beyond x = 35"))
                                                  for g in far]}


def test_a_measure_reports_its_bad_rows_without_raising(client, tmp_path):
    gd.register_measure({"reach": "float64"}, _reach_with_row_errors)
    try:
        p, n = sampled("cuboid.obj", 40, 9)
        manifest = write_dataset(tmp_path / "data", {"c": ("cuboid.obj", {"points": p, "normals": n})})
        s = gd.score_dataset(manifest, tmp_path / "out", client=client, measures=["reach"], chunk=16,
                             progress=False)
        far = np.flatnonzero(p[:, 0, 0] > 35.0)
        assert far.size > 0
        # each row named by its index in the object's arrays, not within its chunk (the chunks
        # finish in any order)
        assert sorted((e.grasp, e.error, e.message) for e in s.errors) == [
            (int(g), "OutOfRangeError", f"points[{g}, 0] is beyond x = 35") for g in far]
        got = object_rows(tmp_path / "out", "c")["reach"].to_numpy(zero_copy_only=False)
        ok = np.setdiff1d(np.arange(40), far)
        assert np.isnan(got[far]).all() and np.array_equal(got[ok], np.abs(p[ok, :, 0]).max(axis=1))
    finally:
        measures._REGISTRY.pop("reach", None)


def test_min_friction_is_a_built_in_column_when_asked_for(client, tmp_path):
    p, n = sampled("cuboid.obj", 30, 5)
    manifest = write_dataset(tmp_path / "data", {"c": ("cuboid.obj", {"points": p, "normals": n})})
    out = tmp_path / "out"
    s = gd.score_dataset(manifest, out, client=client, measures=["w1", "min_friction"], tol=TOL, chunk=8,
                         progress=False)
    assert s.ok and "min_friction" in gd.OPTIONAL and "min_friction" not in gd.BUILTIN
    t = object_rows(out, "c")
    assert t.column_names == ["object", "grasp", "w1", "min_friction"]
    ref = gq.min_friction_batch(p, n, contact="pcwf")
    got = t["min_friction"].to_numpy()
    assert np.array_equal(got, ref)  # bit for bit, NaN-free: inf where no friction suffices
    # the label agrees with the distance: force closure at mu* (1 + 1e-4), not at mu* (1 - 1e-4)
    # (a threshold query at 0 answers "d < 0?" exactly)
    finite = np.flatnonzero(np.isfinite(ref) & (ref > 0))[:5]
    assert len(finite) > 0
    for g in finite:
        hi = gq.distance_batch(p[g:g + 1], n[g:g + 1], mu=ref[g] * (1 + 1e-4), threshold=0.0)
        lo = gq.distance_batch(p[g:g + 1], n[g:g + 1], mu=ref[g] * (1 - 1e-4), threshold=0.0)
        assert hi[0] < 0 <= lo[0], (g, ref[g], hi[0], lo[0])


def test_the_embedded_default_starts_and_closes_a_local_cluster(tmp_path):
    import psutil

    p, n = sampled("cuboid.obj", 24, 21)
    manifest = write_dataset(tmp_path / "data", {"c": ("cuboid.obj", {"points": p, "normals": n})})
    children = {c.pid for c in psutil.Process().children(recursive=True)}
    out = tmp_path / "out"
    s = gd.score_dataset(manifest, out, tol=TOL, progress=False)
    assert s.ok and s.workers >= 1 and s.cores >= 1
    assert_object_equals_direct(out, manifest, "c")
    deadline = time.monotonic() + 20
    while {c.pid for c in psutil.Process().children(recursive=True)} - children and time.monotonic() < deadline:
        time.sleep(0.1)
    assert {c.pid for c in psutil.Process().children(recursive=True)} - children == set()


def run_cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", *args], capture_output=True, text=True, cwd=cwd, timeout=300)


def test_generator_and_cli_end_to_end(client, tmp_path):
    data = tmp_path / "data"
    g = run_cli("graspq.dataset.generate", str(data), "--grasps", "15", "--objects", str(OBJECTS))
    assert g.returncode == 0, g.stderr
    doc = json.loads((data / "manifest.json").read_text())
    names = [o["name"] for o in doc["objects"]]
    assert names == ["cuboid_sampled", "cuboid_antipodal", "mug_sampled", "mug_antipodal",
                     "zq_hammer_sampled", "zq_hammer_antipodal"]
    arrays = np.load(data / "mug_antipodal.npz")
    assert arrays["points"].shape[1:] == (4, 3) and arrays["points"].shape[0] >= 1
    out = tmp_path / "out"
    addr = client.scheduler.address
    r = run_cli("graspq.dataset", str(data / "manifest.json"), str(out), "--scheduler", addr, "--tol", "1e-3",
                "--chunk", "8")
    assert r.returncode == 0, r.stderr
    assert "no errors" in r.stdout and "chunks" in r.stderr and "grasps/s" in r.stderr
    for name in names:
        assert_object_equals_direct(out, data / "manifest.json", name)
    r2 = run_cli("graspq.dataset", str(data / "manifest.json"), str(out), "--scheduler", addr, "--tol", "1e-3")
    assert r2.returncode == 0 and f"skipped {len(chunk_files(out))} complete" in r2.stdout
    # an object that cannot be scored: exit 1, named; an unusable manifest: exit 2
    doc["objects"].append({"name": "ghost", "mesh": "ghost.obj", "grasps": "ghost.npz"})
    (data / "manifest.json").write_text(json.dumps(doc))
    r3 = run_cli("graspq.dataset", str(data / "manifest.json"), str(out), "--scheduler", addr, "--tol", "1e-3",
                 "--no-progress")
    assert r3.returncode == 1 and "  ghost: mesh" in r3.stdout and "grasps/s," not in r3.stderr
    (data / "bad.json").write_text('{"objects": [], "mu": 0.5}')
    r4 = run_cli("graspq.dataset", str(data / "bad.json"), str(tmp_path / "o4"), "--scheduler", addr)
    assert r4.returncode == 2 and "objects must be a non-empty list" in r4.stderr


def test_manifest_errors_name_the_field(tmp_path):
    cases = {
        '{"objects": [{"name": "a", "mesh": "a.obj", "grasps": "a.npz"}], "mu": -1}': "mu must be finite and >= 0",
        '{"objects": [{"name": "a", "mesh": "a.obj", "grasps": "a.npz"}], "contact": "soft"}': "contact must be one of",
        '{"objects": [{"name": "../a", "mesh": "a.obj", "grasps": "a.npz"}]}': r"objects\[0\].name",
        '{"objects": [{"name": "a", "mesh": "a", "grasps": "a"}, {"name": "A", "mesh": "b", "grasps": "b"}]}':
            "share the name",
        '{"objects": [], "friction": 1}': "unknown keys",
        "[1, 2]": "must be a JSON object",
        "{nope": "not JSON",
    }
    for i, (text, message) in enumerate(cases.items()):
        path = tmp_path / f"m{i}.json"
        path.write_text(text)
        with pytest.raises(gd.ManifestError, match=message):
            gd.load_manifest(path)
    m = gd.load_manifest(write_dataset(tmp_path / "d", {"x": ("cuboid.obj", {"points": np.zeros((1, 1, 3)),
                                                                          "normals": np.zeros((1, 1, 3))})}))
    assert (m.contact, m.mu, m.mu_s, m.kn, m.kt) == ("pcwf", 0.5, 0.0, 1.0, 1.0)
    assert m.objects[0].grasps == (tmp_path / "d" / "x.npz").resolve()
    with pytest.raises(ValueError, match="tol"):
        gd.score_dataset(tmp_path / "d" / "manifest.json", tmp_path / "o", tol=2.0)
    with pytest.raises(ValueError, match="chunk"):
        gd.score_dataset(tmp_path / "d" / "manifest.json", tmp_path / "o", chunk=0)
    with pytest.raises(ValueError, match="workers sizes the embedded LocalCluster"):
        gd.score_dataset(tmp_path / "d" / "manifest.json", tmp_path / "o", client=object(), workers=2)
    assert not (tmp_path / "o").exists()  # refused before anything was written


def test_npz_members_are_memory_mapped_and_checked_from_headers(tmp_path):
    from graspq.dataset.arrays import npz_shapes, open_arrays

    p = np.arange(2 * 3 * 3, dtype=float).reshape(2, 3, 3)
    np.savez(tmp_path / "a.npz", points=p, normals=-p, mu=np.array([0.1, 0.2]), labels=np.array(["x", "y"]))
    np.savez_compressed(tmp_path / "b.npz", points=p.astype(np.float32), normals=p)
    assert npz_shapes(tmp_path / "a.npz") == {"points": (2, 3, 3), "normals": (2, 3, 3), "mu": (2,)}
    a = open_arrays(tmp_path / "a.npz")
    assert isinstance(a.points, np.memmap) and np.array_equal(a.points, p) and np.array_equal(a.normals, -p)
    b = open_arrays(tmp_path / "b.npz")
    assert b.points.dtype == np.float64 and np.array_equal(b.points, p) and b.mu is None
    np.savez(tmp_path / "c.npz", points=p, normals=p, mu=np.ones(3))
    with pytest.raises(gd.ArraysError, match=r"mu has shape \(3,\), expected \(2,\)"):
        npz_shapes(tmp_path / "c.npz")
    (tmp_path / "d.npz").write_bytes(b"not a zip")
    with pytest.raises(gd.ArraysError, match="not a readable .npz"):
        npz_shapes(tmp_path / "d.npz")


def test_import_graspq_and_graspq_dataset_need_neither_dask_nor_pyarrow():
    code = (
        "import sys\n"
        "class Block:\n"
        "    def find_spec(self, name, path=None, target=None):\n"
        "        if name.split('.')[0] in ('dask', 'distributed', 'pyarrow'):\n"
        "            raise ImportError('blocked ' + name)\n"
        "sys.meta_path.insert(0, Block())\n"
        "import graspq, graspq.dataset\n"
        "print(sorted(graspq.dataset.registered()))\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == str(sorted(BUILTIN + list(gd.OPTIONAL)))


def _record_batch_threads():
    """Run on each worker: wrap the batch functions the dataset layer calls, recording the
    ``threads`` each call receives (in ``graspq._threads_seen``)."""
    import graspq

    seen = []
    for name in ("score_batch", "min_friction_batch"):
        original = getattr(graspq, name)

        def recording(*args, _original=original, _name=name, **kwargs):
            seen.append((_name, kwargs.get("threads", "not passed")))
            return _original(*args, **kwargs)

        setattr(graspq, name, recording)
    graspq._threads_seen = seen


def _threads_seen():
    import graspq

    return list(getattr(graspq, "_threads_seen", []))


def _threads_option(object, points, normals, mu, options):
    return {"threads_option": np.full(points.shape[0], -1 if options.threads is None else options.threads)}


def test_a_users_own_cluster_gives_every_batch_call_the_workers_thread_count(tmp_path):
    """A user's LocalCluster of 2 one-thread workers, without RAYON_NUM_THREADS:
    every batch call inside a task gets threads=1 (a pool of every core per worker was 1.04x one
    worker on 2 cores). The speed-up itself is not timed here (docs/dataset.md says how)."""
    from graspq.dataset.workers import worker_threads

    assert worker_threads() is None  # not in a worker: all cores
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0",
                           silence_logs=40)
    gd.register_measure({"threads_option": "int64"}, _threads_option)
    try:
        with Client(cluster) as c:
            assert c.submit(worker_threads, pure=False).result() == 1
            c.run(_record_batch_threads)
            p, n = sampled("cuboid.obj", 24, 31)
            manifest = write_dataset(tmp_path / "data", {"c": ("cuboid.obj", {"points": p, "normals": n})})
            out = tmp_path / "out"
            s = gd.score_dataset(manifest, out, client=c, measures=["w1", "min_friction", "threads_option"],
                                 tol=TOL, chunk=6, progress=False)
            assert s.ok
            seen = [call for calls in c.run(_threads_seen).values() for call in calls]
            # 4 chunks, each one score_batch and one min_friction_batch call, all with threads=1
            assert sorted(seen) == [("min_friction_batch", 1)] * 4 + [("score_batch", 1)] * 4
            assert object_rows(out, "c")["threads_option"].to_numpy().tolist() == [1] * 24
            ref = gq.score_batch(gq.Mesh.load(OBJECTS / "cuboid.obj"), p, n, mu=0.5, tol=TOL)
            assert np.array_equal(object_rows(out, "c")["w1"].to_numpy(), ref.w1)  # same values
    finally:
        measures._REGISTRY.pop("threads_option", None)
        cluster.close()


def test_the_built_in_measures_report_bad_rows_by_index_and_score_the_others():
    # no Dask: the measure functions themselves, on grasps of two mu values and a non-finite one
    mesh = gq.Mesh.load(OBJECTS / "cuboid.obj")
    p, n = sampled("cuboid.obj", 12, 4)
    p[7, 1, 2] = np.nan  # the 4th grasp of the mu = 0.3 group: its error is renamed to row 7
    mu = np.where(np.arange(12) % 2 == 0, 0.5, 0.3)
    mu[4] = np.inf
    opts = measures.MeasureOptions(contact="pcwf", mu_s=0.0, kn=1.0, kt=1.0, tol=TOL, tangents=None,
                                   columns=("w1", "force_closure"), threads=1)
    got = measures.score_batch_columns(mesh, p, n, mu, opts)
    errors = got[measures.ROW_ERRORS]
    assert [(g, type(e).__name__, str(e)) for g, e in errors] == [
        (4, "NonFiniteError", "mu[4] is not finite (got inf)"),
        (7, "NonFiniteError", "points[7, 1] is not finite (got NaN)"),
    ]
    assert np.isnan(got["w1"][[4, 7]]).all() and not got["force_closure"][[4, 7]].any()
    for g in (0, 1, 2, 3, 5, 6, 8, 9, 10, 11):
        one = gq.score_batch(mesh, p[g:g + 1], n[g:g + 1], mu=mu[g], tol=TOL, stiffness=False)
        assert got["w1"][g] == one.w1[0] and got["force_closure"][g] == one.force_closure[0]
    mu_star = measures.min_friction_columns(mesh, p, n, mu, opts)
    assert [g for g, _ in mu_star[measures.ROW_ERRORS]] == [7]
    assert np.isnan(mu_star["min_friction"][7])
