#!/usr/bin/env python3
"""Regenerates the committed seed corpora of the fuzz targets (tests/fuzz/corpus/).

    /usr/bin/python3 tests/fuzz/make_corpus.py build/ci/studio/flotsam

fuzz_case_parser: every case in cases/, every case text of tests/scene/test_cases.hpp,
broken variants (one defect each) and cases with --set overrides (the "#--set"
section, see case_parser_fuzz.cpp).
fuzz_run_reader: a tiny valid run.h5 written by `flotsam run` (a body, a gauge,
a probe, three frames, a checkpoint), truncated copies of it, a tiny 3D one
(a box on a mooring line, a gauge, a probe: [n, 3] positions, the quaternion,
/moorings) and a truncated copy of that, its attributes
in a file of HDF5's earliest format (which the reader refuses at the
superblock), and a text file. Needs h5py (python3-h5py).
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
CORPUS = os.path.join(HERE, "corpus")

SMALL = """[case]
name = "tiny"
end_time = 0.02
output_interval = 0.01

[fluid]
spacing = 0.02

[tank]
size = [0.6, 0.4]
water_depth = 0.2

[[body]]
name = "box"
shape = { type = "box", size = [0.1, 0.1] }
position = [0.3, 0.2]
density = 500.0
"""

# One defect each (the kinds of docs/reliability.md's bad-input table)
BROKEN = {
    "syntax": SMALL.replace("end_time = 0.02", "end_time = = 0.02"),
    "unclosed-table": SMALL.replace("[tank]", "[tank"),
    "unknown-key": SMALL.replace("end_time", "end_tme"),
    "unknown-table": SMALL.replace("[tank]", "[tnak]"),
    "wrong-table": SMALL.replace("spacing = 0.02", "spacing = 0.02\nwater_depth = 0.2"),
    "wrong-type": SMALL.replace("spacing = 0.02", 'spacing = "fine"'),
    "short-vector": SMALL.replace("size = [0.6, 0.4]", "size = [0.6]"),
    "unknown-choice": SMALL.replace("spacing = 0.02", 'spacing = 0.02\nkernel = "gauss"'),
    "negative": SMALL.replace("spacing = 0.02", "spacing = -0.02"),
    "nan": SMALL.replace("spacing = 0.02", "spacing = nan"),
    "inf": SMALL.replace("end_time = 0.02", "end_time = inf"),
    "huge-int": SMALL.replace("end_time = 0.02", "end_time = 9223372036854775807"),
    "deep-water": SMALL.replace("water_depth = 0.2", "water_depth = 0.5"),
    "outside": SMALL.replace("[0.3, 0.2]", "[0.58, 0.2]"),
    "mass-and-density": SMALL.replace("density = 500.0", "density = 500.0\nmass = 5.0"),
    "duplicate-body": SMALL + SMALL[SMALL.index("[[body]]"):],
    "missing-mooring-body": SMALL + '\n[[mooring]]\nbody = "buoy"\nanchor = [0.3, 0.0]\nattachment = [0.0, 0.0]\n',
    "low-wedge": SMALL.replace('{ type = "box", size = [0.1, 0.1] }',
                               '{ type = "wedge", deadrise_deg = 45, breadth = 0.2, height = 0.05 }'),
    "polygon-two-points": SMALL.replace('{ type = "box", size = [0.1, 0.1] }',
                                        '{ type = "polygon", points = [[0.0, 0.0], [0.1, 0.0]] }'),
    "table-backwards": SMALL.replace('density = 500.0', 'density = 500.0\nmotion = "prescribed"\n'
                                     'prescribed = { type = "table", y = [[0.2, 0.0], [0.1, 1.0]] }'),
    "empty": "",
}

# A 3D case (read and checked; not simulated yet), and two of its defects
SMALL_3D = """[case]
name = "tiny-3d"
end_time = 0.02

[fluid]
spacing = 0.02

[tank]
size = [0.6, 0.3, 0.4]
water_depth = 0.2

[[body]]
name = "ball"
shape = { type = "sphere", diameter = 0.1 }
position = [0.3, 0.15, 0.2]
orientation = [0.0, 10.0, 0.0]
density = 500.0
dofs = ["x", "z", "pitch"]

[[probe]]
name = "p"
position = [0.1, 0.15, 0.05]
"""
BROKEN["3d-mixed-vector"] = SMALL_3D.replace("[0.3, 0.15, 0.2]", "[0.3, 0.15]")
BROKEN["3d-2d-key"] = SMALL_3D.replace("orientation = [0.0, 10.0, 0.0]", "angle_deg = 10.0")
BROKEN["3d-dimension-disagrees"] = SMALL_3D.replace("[case]", "[case]\ndimension = 2")

# Accepted cases with overrides after "#--set"
WITH_SET = {
    "set-spacing": SMALL + "#--set\nfluid.spacing=0.01\ncase.end_time=0.5\n",
    "set-body": SMALL + "#--set\nbody.box.mass=2.5\nbody.box.shape.size=[0.08, 0.12]\n",
    "set-array-index": SMALL + "[[water]]\nmin = [0.0, 0.2]\nmax = [0.1, 0.3]\n#--set\nwater.0.max=[0.2, 0.3]\nwater[0].min=[0.0, 0.2]\n",
    "set-string": SMALL + '#--set\nfluid.kernel=cubic\ncase.name="other"\n',
    "set-inline-table": SMALL + '#--set\nfluid.viscosity={ model = "laminar_sps", nu = 1.0e-6 }\n',
    "set-bad-key": SMALL + "#--set\nfluid.spacng=0.01\n",
    "set-no-equals": SMALL + "#--set\nfluid.spacing\n",
    "set-no-body": SMALL + "#--set\nbody.nobody.mass=1\n",
    "set-3d-vector": SMALL_3D + "#--set\nbody.ball.position=[0.25, 0.1, 0.2]\nfluid.gravity=[0, 0, -10]\n",
}


def write(target, name, data):
    d = os.path.join(CORPUS, target)
    os.makedirs(d, exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(d, name), mode) as f:
        f.write(data)


def case_parser_seeds():
    for sub in ("", "bench"):
        folder = os.path.join(ROOT, "cases", sub)
        for name in sorted(os.listdir(folder)):
            if name.endswith(".toml"):
                with open(os.path.join(folder, name)) as f:
                    write("fuzz_case_parser", ("bench-" if sub else "case-") + name, f.read())
    with open(os.path.join(ROOT, "tests", "scene", "test_cases.hpp")) as f:
        header = f.read()
    for name, text in re.findall(r'std::string_view (\w+) = R"\((.*?)\)";', header, re.S):
        write("fuzz_case_parser", "test-" + name + ".toml", text)
    write("fuzz_case_parser", "small.toml", SMALL)
    write("fuzz_case_parser", "small-3d.toml", SMALL_3D)
    for name, text in BROKEN.items():
        write("fuzz_case_parser", "broken-" + name + ".toml", text)
    for name, text in WITH_SET.items():
        write("fuzz_case_parser", name + ".toml", text)


RUN_CASE = """[case]
name = "fuzz-seed"
end_time = 0.004
output_interval = 0.002

[fluid]
spacing = 0.02

[tank]
size = [0.2, 0.16]
water_depth = 0.08

[[body]]
name = "box"
shape = { type = "box", size = [0.06, 0.06] }
position = [0.1, 0.09]
density = 500.0

[[gauge]]
name = "g"
x = 0.05

[[probe]]
name = "p"
position = [0.14, 0.06]
"""


RUN_CASE_3D = """[case]
name = "fuzz-seed-3d"
end_time = 0.002
output_interval = 0.002

[fluid]
spacing = 0.04
gravity = [0.0, 0.0, -9.81]

[tank]
size = [0.24, 0.2, 0.2]
water_depth = 0.1

[[body]]
name = "box"
shape = { type = "box", size = [0.12, 0.12, 0.12] }
position = [0.12, 0.1, 0.1]
density = 500.0

[[mooring]]
body = "box"
anchor = [0.12, 0.1, 0.0]
attachment = [0.0, 0.0, -0.06]
slack = 0.01
stiffness = 100.0

[[gauge]]
name = "g"
x = 0.04
y = 0.1

[[probe]]
name = "p"
position = [0.12, 0.1, 0.02]
"""


def run_of(flotsam, tmp, name, text):
    """The bytes of the run.h5 that `flotsam run` writes for the case `text`."""
    case = os.path.join(tmp, name + ".toml")
    with open(case, "w") as f:
        f.write(text)
    out = os.path.join(tmp, name)
    subprocess.run([flotsam, "run", case, "-o", out, "--quiet"], check=True)
    with open(os.path.join(out, "run.h5"), "rb") as f:
        return f.read()


def run_reader_3d_seeds(flotsam):
    tmp = tempfile.mkdtemp(prefix="flotsam-corpus-")
    try:
        data = run_of(flotsam, tmp, "case-3d", RUN_CASE_3D)
        write("fuzz_run_reader", "run-3d.h5", data)
        write("fuzz_run_reader", "run-3d-cut50.h5", data[: len(data) // 2])
    finally:
        shutil.rmtree(tmp)


def run_reader_seeds(flotsam):
    tmp = tempfile.mkdtemp(prefix="flotsam-corpus-")
    try:
        case = os.path.join(tmp, "case.toml")
        with open(case, "w") as f:
            f.write(RUN_CASE)
        out = os.path.join(tmp, "out")
        subprocess.run([flotsam, "run", case, "-o", out, "--quiet"], check=True)
        with open(os.path.join(out, "run.h5"), "rb") as f:
            data = f.read()
        write("fuzz_run_reader", "run.h5", data)
        for fraction in (0.9, 0.5, 0.1):
            write("fuzz_run_reader", "run-cut%02d.h5" % (fraction * 100), data[: int(len(data) * fraction)])
        # The same groups and datasets in HDF5's earliest format (what h5py writes by
        # default): refused at its superblock (the reader opens the latest format only)
        import h5py
        with h5py.File(os.path.join(out, "run.h5"), "r") as src, \
                h5py.File(os.path.join(tmp, "old.h5"), "w", libver="earliest") as dst:
            for name in src.attrs:
                dst.attrs[name] = src.attrs[name]
        with open(os.path.join(tmp, "old.h5"), "rb") as f:
            write("fuzz_run_reader", "earliest-format.h5", f.read())
        write("fuzz_run_reader", "text.h5", "not an HDF5 file\n")
    finally:
        shutil.rmtree(tmp)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    for target in ("fuzz_case_parser", "fuzz_run_reader"):
        shutil.rmtree(os.path.join(CORPUS, target), ignore_errors=True)
    case_parser_seeds()
    run_reader_seeds(os.path.abspath(sys.argv[1]))
    run_reader_3d_seeds(os.path.abspath(sys.argv[1]))


if __name__ == "__main__":
    main()
