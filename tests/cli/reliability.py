#!/usr/bin/env python3
"""Issue 34: odd inputs and interrupts, as a hostile but realistic user meets them.

Each case runs the command as a user would and asserts the exit status, the message, the
files left behind (none half-written, none replaced by a failed run, no temporaries) and, where
the issue saw a hang or a blow-up, a bound on time or memory. Against the build before these
fixes (b5d5a22) every case failed but `scene-fuzz` (the fuzz run: 30 mutated scenes, none
crashed before either): hangs on FIFOs, 3.2 GB read for a 3 GB non-field, late or misleading
errors, infinities written for 1e155 stresses, SIGTERM exiting 130, a page ignoring SIGINT.

    reliability.py TENSORLOOM SCENES_DIR [CASE ...]
"""
import os
import shutil
import signal
import subprocess
import sys
import time

TL, SCENES = sys.argv[1], sys.argv[2]
ONLY = set(sys.argv[3:])
WORK = os.path.abspath("reliability_work")
FIG4A = os.path.join(SCENES, "fig4a-major-even.json")
FIG6A = os.path.join(SCENES, "fig6a-both-eigenvalue-colour.json")
CACHE = os.path.join(WORK, "cache")  # one segmentation cache for the cases that only need one
SMALL = ["--size", "64x0", "--cache-dir", CACHE, "-q"]


def run(args, timeout=120, **kw):
    """(status, stderr, seconds) of one tensorloom run; a hang past `timeout` fails the case."""
    t0 = time.monotonic()
    p = subprocess.run([TL] + args, cwd=WORK, capture_output=True, text=True, timeout=timeout,
                       **kw)
    return p.returncode, p.stderr, time.monotonic() - t0


def expect(cond, what, detail=""):
    if not cond:
        raise AssertionError(what + (": " + detail if detail else ""))


def refused(args, message, timeout=60):
    status, err, _ = run(args, timeout)
    expect(status == 2, f"exit 2 for {args}", f"got {status}: {err[-400:]}")
    expect(message in err, f"the message names the cause ({message!r})", err[-400:])
    expect("internal error" not in err, "not an internal error", err[-400:])
    return err


def peak_mb(args, timeout=60):
    """The peak resident memory of one tensorloom run, in MB (measured in a process of its own,
    so that no earlier run's peak counts)."""
    probe = ("import resource, subprocess, sys; subprocess.run(sys.argv[1:], capture_output=True);"
             "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    p = subprocess.run([sys.executable, "-c", probe, TL] + args, cwd=WORK, capture_output=True,
                       text=True, timeout=timeout)
    return int(p.stdout) / 1024


def temporaries(folder):
    return [f for f in os.listdir(folder) if ".tmp-" in f]


def path(name):
    return os.path.join(WORK, name)


def write(name, text):
    with open(path(name), "w") as f:
        f.write(text)


def dead_pid():
    """A pid no process has: above the kernel's pid_max."""
    with open("/proc/sys/kernel/pid_max") as f:
        return int(f.read()) + 1


# --- item 8: the command line's own errors exit 2, as documented ----------------------------
def case_cli_range_error():
    status, err, _ = run(["render", FIG4A, "--spp", "abc"])
    expect(status == 2, "a CLI11 range error exits 2", f"got {status}")
    status, _, _ = run(["render"])
    expect(status == 2, "a missing argument exits 2", f"got {status}")
    status, out, _ = run(["--version"])
    expect(status == 0, "--version exits 0")


# --- item 4 and the fuzz: deep nesting and huge numbers in a scene ---------------------------
def case_scene_deep_nesting():
    deep = 100000
    write("deep.json", '{"layers": ' + '[{"type": "group", "layers": ' * deep + "[]" +
          "}]" * deep + "}")
    refused(["render", "deep.json", "-o", "deep.exr"], "nested deeper than")
    expect(not os.path.exists(path("deep.exr")), "nothing written")
    refused(["render", FIG4A, "--set", "film.spp=" + "[" * 5000 + "]" * 5000, "-o", "d.exr"],
            "nested deeper than")


def case_scene_huge_number():
    write("huge.json", '{"film": {"spp": 1e400}}')
    refused(["render", "huge.json", "-o", "h.exr"], "too large for a double")
    refused(["render", FIG4A, "--set", "film.spp=1e400", "-o", "h.exr"], "film.spp")


def case_scene_fuzz():
    """A short fuzz run of the scene reader: mutated default scenes are refused cleanly (exit 2)
    or rendered (exit 0), never a crash or an internal error."""
    import json
    import random
    rng = random.Random(34)
    with open(os.path.join(SCENES, "default.json")) as f:
        base = json.load(f)
    values = [1e308, -1e308, 5e-324, 0, -1, 2**63, "", "x" * 10000, [], {}, None, True,
              [[[[[[[[1]]]]]]]], float("nan") if False else 1e30]

    def mutate(node, depth=0):
        if isinstance(node, dict) and node and rng.random() < 0.8:
            k = rng.choice(list(node))
            if rng.random() < 0.3 or depth > 4:
                node[k] = rng.choice(values)
            else:
                mutate(node[k], depth + 1)
        elif isinstance(node, list) and node:
            i = rng.randrange(len(node))
            if rng.random() < 0.5:
                node[i] = rng.choice(values)
            else:
                mutate(node[i], depth + 1)
    statuses = {}
    for n in range(30):
        scene = json.loads(json.dumps(base))
        for _ in range(rng.randint(1, 3)):
            mutate(scene)
        write("fuzz.json", json.dumps(scene))
        status, err, _ = run(["render", "fuzz.json", "--size", "32x0", "--spp", "1",
                              "--cache-dir", CACHE, "-q", "-o", "fuzz.exr"], timeout=300)
        expect(status in (0, 2), f"fuzz scene {n}: exit 0 or 2", f"got {status}: {err[-300:]}")
        expect("internal error" not in err, f"fuzz scene {n}: no internal error", err[-300:])
        statuses[status] = statuses.get(status, 0) + 1
    print(f"  fuzz: 30 mutated scenes, exits {statuses}")


# --- item 5: a FIFO, a device or a folder is refused before it is opened ---------------------
def case_fifo_inputs():
    for name in ("pipe.vtu", "pipe.json"):
        if os.path.exists(path(name)):
            os.remove(path(name))
        os.mkfifo(path(name))
    refused(["info", "pipe.vtu"], "is a FIFO", timeout=20)
    refused(["render", "pipe.vtu"], "is a FIFO", timeout=20)
    refused(["render", "pipe.json"], "is a FIFO", timeout=20)
    refused(["info", "/dev/zero"], "is a device", timeout=20)
    refused(["info", WORK], "is a folder", timeout=20)


def case_cache_fifo_and_folder():
    cache = path("odd_cache")
    shutil.rmtree(cache, ignore_errors=True)
    args = ["render", FIG4A, "--size", "32x0", "--cache-dir", cache, "-q", "-o", "c.exr"]
    status, err, _ = run(args)
    expect(status == 0, "first render", err)
    files = sorted(f for f in os.listdir(cache) if f.endswith(".bin"))
    expect(len(files) >= 2, "cache files written", str(files))
    for kind, make in (("is a FIFO", os.mkfifo), ("is a folder", os.mkdir)):
        for f in files:
            p = os.path.join(cache, f)
            shutil.rmtree(p) if os.path.isdir(p) else os.remove(p)
            make(p)
        status, err, _ = run(args, timeout=60)
        expect(status == 0, f"a cache file that {kind}: recomputed, exit 0", f"{status}: {err}")
        expect(kind in err and "recomputing" in err, "the warning says what the path is", err)


def case_big_file_judged_by_its_start():
    big = path("not_a_field.dat")
    with open(big, "wb") as f:
        f.truncate(3 << 30)  # 3 GB of zeros, sparse on disk
    refused(["info", big], "not a format tensorloom reads", timeout=60)
    peak = peak_mb(["info", big])
    os.remove(big)
    expect(peak < 1000, "not read whole", f"peak {peak:.0f} MB for a 3 GB file")


def case_builtin_resolution_estimated_first():
    """16385² (allowed) once allocated 4 GB and ran on; refused at once, in little memory."""
    refused(["field", "--resolution", "16385", "-o", "huge.vtu"], "needs about", timeout=30)
    refused(["render", FIG4A, "--set", 'field.builtin.resolution="16385"', "--no-cache",
             "-o", "huge.exr"], "field.builtin.resolution: preparing a field", timeout=30)
    peak = peak_mb(["field", "--resolution", "16385", "-o", "huge.vtu"])
    expect(peak < 1000, "refused before the field is made", f"peak {peak:.0f} MB")
    expect(not os.path.exists(path("huge.vtu")), "nothing written")


# --- item 8: every output is checked before the long work ----------------------------------
def case_outputs_checked_first():
    fresh = path("never_made_cache")
    shutil.rmtree(fresh, ignore_errors=True)
    base = ["render", FIG4A, "--size", "32x0", "--cache-dir", fresh, "-q"]
    refused(base + ["-o", "a.exr", "-o", "./a.exr"], "named twice")
    refused(base + ["-o", "a.exr", "-o", "no_such_folder/a.pdf"], "does not exist")
    os.makedirs(path("folder.png"), exist_ok=True)
    refused(base + ["-o", "folder.png"], "a folder has this name")
    refused(["segment", "--resolution", "65", "--cache-dir", fresh, "--json", "r.json",
             "--png", "no_such_folder/r.png"], "does not exist")
    refused(["field", "--resolution", "65", "-o", "no_such_folder/f.vtu"], "does not exist")
    expect(not os.path.exists(fresh), "refused before the segmentation (no cache made)")
    expect(not os.path.exists(path("a.exr")), "no output written")


def case_page_too_large_refused_before_render():
    for f in ("pg.exr", "pg.pdf", "pg.svg", "pg.png"):
        if os.path.exists(path(f)):
            os.remove(path(f))
    refused(["render", FIG6A, *SMALL, "--set", "film.dpi=100000", "--set",
             "annotations.font_pt=10", "-o", "pg.exr", "-o", "pg.pdf", "-o", "pg.svg",
             "-o", "pg.png"], "more than the limit")
    left = [f for f in ("pg.exr", "pg.pdf", "pg.svg", "pg.png") if os.path.exists(path(f))]
    expect(not left, "no output of the refused run", str(left))
    refused(["render", FIG6A, *SMALL, "--set", "film.dpi=600", "--set",
             "annotations.font_pt=200", "-o", "pg.png"], "--max-page-pixels")


def case_derived_dpi_range_checked():
    refused(["render", FIG4A, "--set", "film.size_mm=[0.01,0]", "--size", "4000x0", "-o",
             "dpi.exr"], "dpi, outside [1, 100000]")


# --- item 4: stresses beyond what the EXR's data channels hold -----------------------------
def case_huge_stresses_render():
    for m in ("1e155", "1e300", "1e-300"):
        args = ["render", FIG4A, "--size", "32x0", "--no-cache", "-q", "--set",
                f"field.builtin.magnitude={m}"]
        status, err, _ = run(args + ["-o", "huge.png"])
        expect(status == 0, f"magnitude {m}: the colour preview renders", err[-300:])
        refused(args + ["-o", "huge.exr"], "32-bit data channels")


# --- item 7: temporaries of killed runs are swept ------------------------------------------
def case_stale_temporaries_swept():
    cache = path("sweep_cache")
    os.makedirs(cache, exist_ok=True)
    stale = [os.path.join(cache, f"phase-0123.bin.tmp-{dead_pid()}"),
             path(f"sweep.tmp-{dead_pid()}.exr")]
    live = [os.path.join(cache, f"segmentation-0123.bin.tmp-{os.getpid()}"),
            path(f"other.tmp-{dead_pid()}.exr")]  # not an output of this run: left alone
    for f in stale + live:
        write(f, "partial")
    status, err, _ = run(["render", FIG4A, "--size", "32x0", "--cache-dir", cache, "-q",
                          "-o", "sweep.exr"])
    expect(status == 0, "render", err)
    expect(not any(os.path.exists(f) for f in stale), "stale temporaries removed")
    expect(all(os.path.exists(f) for f in live), "a live process's and others' kept")
    for f in live:
        os.remove(f)


def case_cache_appended_bytes():
    cache = path("append_cache")
    shutil.rmtree(cache, ignore_errors=True)
    args = ["render", FIG4A, "--size", "32x0", "--cache-dir", cache, "-q", "-o", "ap.exr"]
    expect(run(args)[0] == 0, "first render")
    seg = [f for f in os.listdir(cache) if f.startswith("segmentation-")][0]
    with open(os.path.join(cache, seg), "ab") as f:
        f.write(b"appended")
    p = subprocess.run([TL] + [a for a in args if a != "-q"], cwd=WORK, capture_output=True,
                       text=True, timeout=120)
    expect(p.returncode == 0 and "bytes appended" in p.stderr and "truncated" not in p.stderr,
           "appended bytes are called appended", p.stderr)
    expect("(from cache)" not in p.stdout, "a recomputed segmentation is not 'from cache'",
           p.stdout)


# --- item 2: assemble refuses crops of another render ---------------------------------------
def farm(out, spp=1):
    """The farm's stdout."""
    p = subprocess.run([TL, "farm", "farm_scene.json", "--tasks", "2", "--out", out, "--size",
                        "128x0", "--spp", str(spp), "--threads", "1", "-o", "final.exr",
                        "-o", "final.png"], cwd=WORK, capture_output=True, text=True,
                       timeout=300)
    expect(p.returncode == 0, "farm", p.stderr)
    return p.stdout


def task(out, k):
    p = subprocess.run([os.path.join(WORK, out, "task.sh"), str(k)], cwd=WORK,
                       capture_output=True, text=True, timeout=300)
    expect(p.returncode == 0, f"task {k}", p.stderr[-300:])


def case_assemble_refuses_other_renders():
    import json
    with open(os.path.join(SCENES, "default.json")) as f:
        scene = json.load(f)
    scene["field"]["builtin"]["resolution"] = "65"
    write("farm_scene.json", json.dumps(scene))
    out = "farm_identity"
    shutil.rmtree(path(out), ignore_errors=True)
    farm(out)
    task(out, 0)
    task(out, 1)
    expect(run(["assemble", out, "-q"])[0] == 0, "the farm assembles")
    # The scene edited between tasks: crop 1 rendered again from the edited scene.
    scene["film"]["seed"] = 7
    write("farm_scene.json", json.dumps(scene))
    task(out, 1)
    err = refused(["assemble", out], "rendered from another scene than the farm's")
    expect("crop-0001.exr" in err and "libpng" not in err, "names the crop, no libpng noise", err)
    # A farm written again into the folder (other spp): the old crops are removed.
    said = farm(out, spp=2)
    expect("removed 4 crop files" in said, "the old crops are removed", said)
    refused(["assemble", out], "has not been rendered")
    task(out, 0)
    task(out, 1)
    # A preview crop of another render in place of one of this farm's.
    other = "farm_other"
    shutil.rmtree(path(other), ignore_errors=True)
    scene["film"]["seed"] = 8
    write("farm_scene.json", json.dumps(scene))
    farm(other, spp=2)
    task(other, 1)
    shutil.copy(path(f"{other}/crops/crop-0001.png"), path(f"{out}/crops/crop-0001.png"))
    with open(path(f"{out}/final.exr"), "rb") as f:
        before = f.read()
    err = refused(["assemble", out], "rendered from another scene than the farm's")
    expect("crop-0001.png" in err and "libpng" not in err, "names the preview crop", err)
    with open(path(f"{out}/final.exr"), "rb") as f:
        expect(f.read() == before, "the earlier assembly is left as it was")
    expect(not temporaries(path(out)), "no temporaries", str(temporaries(path(out))))


def case_farm_refuses_annotations_in_exr():
    refused(["farm", FIG6A, "--tasks", "2", "--out", "farm_annotated", "-o", "f.exr", "--set",
             "output.annotations_in_exr=true", "--set", "annotations.placement=inside-top-left"],
            "annotations are drawn on the whole image")


# --- item 9: a field with no principal directions says so ----------------------------------
def constant_field(name, xx, yy):
    """A constant tensor on a 17² grid of [-1, 1]², as legacy VTK."""
    n = 17
    pts = [(-1 + i / 8, -1 + j / 8) for j in range(n) for i in range(n)]
    tris = []
    for j in range(n - 1):
        for i in range(n - 1):
            v = j * n + i
            tris += [(v, v + 1, v + n + 1), (v, v + n + 1, v + n)]
    write(name, "# vtk DataFile Version 3.0\nc\nASCII\nDATASET UNSTRUCTURED_GRID\n" +
          f"POINTS {len(pts)} double\n" + "".join(f"{x} {y} 0\n" for x, y in pts) +
          f"CELLS {len(tris)} {4 * len(tris)}\n" +
          "".join(f"3 {a} {b} {c}\n" for a, b, c in tris) +
          f"CELL_TYPES {len(tris)}\n" + "5\n" * len(tris) +
          f"POINT_DATA {len(pts)}\nTENSORS stress double\n" +
          f"{xx} 0 0\n0 {yy} 0\n0 0 0\n" * len(pts))


def case_isotropic_field_says_so():
    constant_field("isotropic.vtk", -2, -2)
    constant_field("anisotropic.vtk", -2, -1)
    for name, isotropic in (("isotropic", True), ("anisotropic", False)):
        status, err, _ = run(["render", f"{name}.vtk", "--size", "64x0", "--no-cache", "-q",
                              "-o", f"{name}.exr"])
        expect(status == 0, f"{name} renders", err)
        info = subprocess.run(["oiiotool", "--info", "-v", f"{name}.exr"], cwd=WORK,
                              capture_output=True, text=True).stdout
        said = "isotropic everywhere" in err, "tensorloom:note" in info
        expect(said == (isotropic, isotropic), f"{name}: the warning and the EXR's note",
               f"stderr {said[0]}, note {said[1]}")


# --- items 5, 6: a signal ends every phase promptly, leaving the old outputs -----------------
def signalled(args, sig, delay, outputs, bound):
    for o in outputs:
        write(o, "old " + o)
    t0 = time.monotonic()
    p = subprocess.Popen([TL] + args + sum((["-o", o] for o in outputs), []), cwd=WORK,
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    time.sleep(delay)
    if p.poll() is not None:
        raise AssertionError(f"ended (exit {p.returncode}) before the signal at {delay} s: "
                             "the case needs longer work")
    p.send_signal(sig)
    try:
        _, err = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        raise AssertionError(f"still running 60 s after signal {sig} at {delay} s")
    took = time.monotonic() - t0 - delay
    if p.returncode == 0:
        raise AssertionError(f"exit 0 after signal {sig} at {delay} s: the signal was ignored")
    want = 128 + sig
    expect(p.returncode in (want, -sig), f"exit {want} after signal {sig} at {delay} s",
           f"got {p.returncode}: {err[-300:]}")
    expect(took < bound, f"ends within {bound} s of the signal", f"took {took:.1f} s")
    for o in outputs:
        with open(path(o)) as f:
            expect(f.read() == "old " + o, f"{o} left as it was")
    expect(not temporaries(WORK), "no temporaries left", str(temporaries(WORK)))
    return took


def case_signal_while_preparing():
    # The default scene on a 1025² field: about 6 s of field, segmentation, cells and phases
    # (its 513² field is prepared in under 2 s now), signalled in each.
    cache = path("signal_cache")
    for delay in (1.0, 2.5, 4.0):
        shutil.rmtree(cache, ignore_errors=True)
        signalled(["render", os.path.join(SCENES, "default.json"), "--size", "256x0",
                   "--set", 'field.builtin.resolution="1025"', "--cache-dir", cache, "-q"],
                  signal.SIGTERM, delay, ["sg.exr", "sg.png"], 4)
        if os.path.isdir(cache):
            expect(not temporaries(cache), "no cache temporaries left", str(temporaries(cache)))


def case_signal_while_rendering():
    signalled(["render", FIG4A, "--size", "3000x0", "--spp", "16", "--cache-dir", CACHE, "-q"],
              signal.SIGTERM, 3.0, ["sr.exr", "sr.png"], 4)


def case_signal_while_drawing_the_page():
    # The page (about 2e8 pixels at 800 dpi) takes seconds to draw after a 64 px render from
    # the cache: 5.8 s in all here since its PNG is written by libpng (3.5 s at 600 dpi, too
    # close to the signal), signalled at 2.5 s, well inside the drawing.
    args = ["render", FIG6A, *SMALL, "--set", "film.dpi=800", "--set", "annotations.font_pt=80"]
    signalled(args, signal.SIGINT, 2.5, ["page.png", "page.svg", "page.pdf"], 4)


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    # The shared cache, and the page scene's, made once.
    for scene in (FIG4A, FIG6A):
        status, err, _ = run(["render", scene, *SMALL, "-o", "warm.exr"], timeout=600)
        expect(status == 0, "warm-up render", err)
    cases = [(n[5:].replace("_", "-"), f) for n, f in globals().items() if n.startswith("case_")]
    failed = []
    for name, case in cases:
        if ONLY and name not in ONLY:
            continue
        try:
            case()
            print(f"ok   {name}")
        except (AssertionError, subprocess.TimeoutExpired) as e:
            print(f"FAIL {name}: {e}")
            failed.append(name)
    if failed:
        print(f"{len(failed)} failed: {' '.join(failed)}")
        sys.exit(1)
    print("reliability-ok")


main()
