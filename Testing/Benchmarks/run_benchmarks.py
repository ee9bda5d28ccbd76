"""`make bench`: builds the benchmark meshes, runs the benchmarks side by side against VTK's
stock paths, and writes the results into docs/benchmarks.md.

  sh Module/with-xvfb.sh /usr/bin/python3 Testing/Benchmarks/run_benchmarks.py \\
    [--build-dir build] [--quick] [--output FILE] [--meshes-only]

The benchmark programs (NNSVolumeBenchmarkSort, ...SortMemory, ...Render) must be built in the
build folder; `make bench` builds them first.  The meshes go under BUILD/bench/meshes and are
built once: a mesh is built again only when it is missing or its generator (the script or
program that makes it, its settings, the version of the tool it runs) has changed, which a
stamp file beside the mesh records.  Debian packages a generator needs (openfoam,
openfoam-examples, python3-venv) are installed with apt-get as Module/install-dependencies.sh
does; gmsh comes from PyPI into a virtual environment under BUILD/bench.

--quick runs the quick form: small wavelets and the committed meshes only, fewer views and
frames, one rank; it writes BUILD/bench/benchmarks-quick.md and leaves docs/benchmarks.md alone.
"""
import argparse
import datetime
import glob
import hashlib
import os
import shlex
import shutil
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
DATA = os.path.join(ROOT, "Testing", "Data")
DOC = os.path.join(ROOT, "docs", "benchmarks.md")
PYTHON = "/usr/bin/python3"
GMSH_PIN = "gmsh==4.15.2"
# The finer background mesh of the snappyHexMesh flange: its whole cells are the committed
# Testing/Data/openfoam/flange-xl-whole.vtu, and its decomposed twin is the large flange.
FLANGE_BLOCKS = "33 26 20"
GMSH_LARGE_SIZE = "0.035"
# One program that runs longer than this has hung (an X server lost, an MPI rank stuck).
PROGRAM_TIMEOUT = 1800

# What each form runs.  Once the meshes are built, the full form takes about 6 minutes on two
# idle cores and stays within 15 on two shared with other builds; the quick form within 3.
# The frame-time benchmark is the longest (llvmpipe's frames at 320,000 tetrahedra take
# seconds of CPU each), so it and ParaView's time few frames: their CPU-time and frame-time
# ratios repeat well over few frames.
FULL = dict(
    name="full",
    wavelet_cells=1000000,
    large_meshes=True,
    sort_views=5,
    list_limit=20,
    memory_size=58,
    render_max_cells=320000,
    render_frames=3,
    window=512,
    pv_extent=20,
    pv_frames=5,
    pv_ranks=[1, 2],
    tf_wavelet="wavelet-40.vtu",
    tf_frames=5,
    tf_size=400,
    cc_blocks=8,
    cc_frames=5,
    cc_size=300,
)
QUICK = dict(
    name="quick",
    wavelet_cells=60000,
    large_meshes=False,
    sort_views=3,
    list_limit=0.5,
    memory_size=22,
    render_max_cells=60000,
    render_frames=3,
    window=256,
    pv_extent=12,
    pv_frames=3,
    pv_ranks=[1],
    tf_wavelet="wavelet-22.vtu",
    tf_frames=2,
    tf_size=256,
    cc_blocks=4,
    cc_frames=2,
    cc_size=200,
)

# The transfer functions' small real mesh: large whole polyhedra, few cells, so that the
# fragments' cost shows beside the wavelet's and the flange's.
TRANSFER_MESH = "openfoam/opposite_walls-whole.vtu"
COMMITTED_MESHES = ["openfoam/flange-whole.vtu", "openfoam/flange-decomposed.vtu",
                    "openfoam/opposite_walls-whole.vtu",
                    "openfoam/opposite_walls-decomposed.vtu", "gmsh/part-mixed.vtu",
                    "gmsh/part-tetra.vtu", "openfoam/flange-xl-whole.vtu"]


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog="run_benchmarks.py",
        description="Builds the benchmark meshes, runs NNSVolume's benchmarks against VTK's "
                    "stock paths and writes the results section of docs/benchmarks.md "
                    "(`make bench`; `BENCH_QUICK=1 make bench` for --quick).  Needs an X "
                    "display: run it under sh Module/with-xvfb.sh.")
    parser.add_argument("--build-dir", default="build", metavar="DIR",
                        help="the build folder with bin/ and lib/ (default build)")
    parser.add_argument("--quick", action="store_true",
                        help="the quick form: smaller meshes, fewer views, frames and ranks; "
                             "writes BUILD/bench/benchmarks-quick.md instead of the docs")
    parser.add_argument("--output", metavar="FILE",
                        help="the Markdown file to write (default docs/benchmarks.md, or "
                             "BUILD/bench/benchmarks-quick.md with --quick)")
    parser.add_argument("--meshes-only", action="store_true",
                        help="build the meshes and stop")
    return parser.parse_args(argv)


def say(text=""):
    print(text, flush=True)


def relative(path):
    return os.path.relpath(path, ROOT)


# --- Debian packages, as Module/install-dependencies.sh installs them --------------------

def missing_packages(packages):
    missing = []
    for package in packages:
        status = subprocess.run(["dpkg-query", "-W", "-f=${db:Status-Status}", package],
                                capture_output=True, text=True).stdout
        if status != "installed":
            missing.append(package)
    return missing


def install_packages(packages, purpose):
    missing = missing_packages(packages)
    if not missing:
        return
    say(f"{purpose} needs these Debian packages: {' '.join(missing)}")
    if os.geteuid() != 0:
        sys.exit(f"Run as root, or install them first: sudo apt-get install {' '.join(missing)}")
    environment = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    subprocess.run(["apt-get", "update"], check=True, env=environment)
    subprocess.run(["apt-get", "install", "-y", "--no-install-recommends"] + missing,
                   check=True, env=environment)


def package_version(package):
    return subprocess.run(["dpkg-query", "-W", "-f=${Version}", package],
                          capture_output=True, text=True).stdout


# --- Meshes, built once ------------------------------------------------------------------

def generator_key(files, *settings):
    """What a generator is, as the text of its stamp: each file's digest, then the settings."""
    lines = []
    for path in files:
        with open(path, "rb") as f:
            lines.append(f"{hashlib.sha256(f.read()).hexdigest()}  {relative(path)}")
    lines += [str(setting) for setting in settings]
    return "\n".join(lines)


class Mesh:
    """One built mesh: its file, the stamp beside it, and how long it took."""

    def __init__(self, path, key, also=()):
        self.path = path
        self.stamp = path + ".stamp"
        self.key = key
        self.also = also  # more files the generator makes beside it
        self.seconds = None  # None: reused

    def current(self):
        if not os.path.isfile(self.path) or not os.path.isfile(self.stamp):
            return False
        if not all(os.path.exists(p) for p in self.also):
            return False
        return read_text(self.stamp) == self.key

    def build(self, make):
        if self.current():
            say(f"  {relative(self.path)}: up to date")
            return
        if os.path.exists(self.stamp):
            os.remove(self.stamp)
        start = time.monotonic()
        make()
        if not os.path.isfile(self.path):
            sys.exit(f"{relative(self.path)} was not made")
        with open(self.stamp, "w") as f:
            f.write(self.key + "\n")
        self.seconds = time.monotonic() - start
        say(f"  {relative(self.path)}: built in {self.seconds:.0f} s")


def build_wavelets(bench, build, cells):
    """The tetrahedralised wavelets of the sort, memory and frame-time benchmarks."""
    folder = os.path.join(bench, "meshes", "wavelets")
    program = os.path.join(build, "bin", "NNSVolumeBenchmarkWavelets")
    key = generator_key([os.path.join(HERE, "NNSBenchmarkData.h"),
                         os.path.join(HERE, "BenchmarkWavelets.cxx")])
    # The folder's stamp names the generator; the program adds the sizes that are missing.
    stamp = os.path.join(folder, "wavelets.stamp")
    if not os.path.isfile(stamp) or read_text(stamp) != key:
        shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder, exist_ok=True)
    start = time.monotonic()
    output = run_quietly([program, "--out", folder, "--max-cells", str(cells)])
    with open(stamp, "w") as f:
        f.write(key + "\n")
    written = [line for line in output.splitlines() if line.startswith("wrote ")]
    kept = [line for line in output.splitlines() if line.startswith("kept ")]
    for line in written:
        say("  " + line.replace(ROOT + "/", ""))
    say(f"  {relative(folder)}: {len(written)} wavelets written in "
        f"{time.monotonic() - start:.0f} s, {len(kept)} up to date")
    return folder


def build_flange(bench):
    """The decomposed flange-xl: snappyHexMesh's flange on the finer background mesh, and the
    same mesh as an OpenFOAM case (flange-xl-case/case.foam) for ParaView's reader."""
    script = os.path.join(DATA, "openfoam", "make_mesh.sh")
    case = os.path.join(bench, "meshes", "flange-xl-case")
    mesh = Mesh(os.path.join(bench, "meshes", "flange-xl-decomposed.vtu"), None,
                also=[os.path.join(case, "case.foam")])
    install_packages(["openfoam", "openfoam-examples"], "The large flange")
    mesh.key = generator_key([script, os.path.join(DATA, "openfoam", "write_vtu.py")],
                             "FLANGE_BLOCKS=" + FLANGE_BLOCKS,
                             "openfoam " + package_version("openfoam"),
                             "openfoam-examples " + package_version("openfoam-examples"))

    def make():
        work = os.path.join(bench, "work", "flange-xl")
        scratch = os.path.join(bench, "work", "tmp")
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)
        os.makedirs(scratch, exist_ok=True)
        # make_mesh.sh runs the tutorial in a mktemp folder: under BUILD/bench too.
        environment = dict(os.environ, FLANGE_BLOCKS=FLANGE_BLOCKS, TMPDIR=scratch)
        run_quietly(["sh", script, work], env=environment)
        os.replace(os.path.join(work, "flange-decomposed.vtu"), mesh.path)
        shutil.rmtree(case, ignore_errors=True)
        os.replace(os.path.join(work, "flange-case"), case)
        if sha256(os.path.join(work, "flange-whole.vtu")) != sha256(
                os.path.join(DATA, "openfoam", "flange-xl-whole.vtu")):
            say("  note: its whole cells differ from Testing/Data/openfoam/flange-xl-whole.vtu")
        shutil.rmtree(os.path.join(bench, "work"), ignore_errors=True)

    mesh.build(make)
    mesh.case = os.path.join(case, "case.foam")
    return mesh


def gmsh_python(bench):
    """The virtual environment's Python with gmsh from PyPI (and Debian's VTK through
    --system-site-packages)."""
    venv = os.path.join(bench, "gmsh-venv")
    python = os.path.join(venv, "bin", "python")
    version = GMSH_PIN.split("==")[1]
    probe = [python, "-c", "import gmsh, sys; sys.exit(gmsh.__version__ != %r)" % version]
    if os.path.isfile(python) and subprocess.run(probe, capture_output=True).returncode == 0:
        return python
    install_packages(["python3-venv", "python3-numpy"], "The large gmsh part")
    shutil.rmtree(venv, ignore_errors=True)
    run_quietly([PYTHON, "-m", "venv", "--system-site-packages", venv])
    run_quietly([os.path.join(venv, "bin", "pip"), "install", "--quiet", GMSH_PIN])
    return python


def build_gmsh_part(bench):
    """gmsh's boolean.geo at mesh size 0.035 (make_meshes.py --large)."""
    folder = os.path.join(DATA, "gmsh")
    scripts = [os.path.join(folder, "make_meshes.py"), os.path.join(folder, "check_meshes.py")]
    mesh = Mesh(os.path.join(bench, "meshes", "part-tetra-large.vtu"),
                generator_key(scripts, "--large " + GMSH_LARGE_SIZE, GMSH_PIN))

    def make():
        python = gmsh_python(bench)
        # Without check_meshes.py's check of every cell, which takes longer than the meshing;
        # `python3 Testing/Data/gmsh/check_meshes.py BUILD/bench/meshes/part-tetra-large.vtu`
        # runs it.
        run_quietly([python, scripts[0], "--large", GMSH_LARGE_SIZE, "--no-check",
                     "--out", os.path.dirname(mesh.path)])

    mesh.build(make)
    return mesh


def read_text(path):
    with open(path) as f:
        return f.read().strip()


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


# --- Running the programs ----------------------------------------------------------------

def run_quietly(command, env=None):
    """Runs a step whose output matters only when it fails."""
    result = subprocess.run(command, capture_output=True, text=True, env=env)
    if result.returncode != 0:
        sys.stdout.write(result.stdout[-4000:])
        sys.stderr.write(result.stderr[-4000:])
        sys.exit(f"failed ({result.returncode}): {shlex.join(command)}")
    return result.stdout


class Run:
    """One benchmark program's run: its command, what it printed, how long it took."""

    def __init__(self, title, command):
        self.title = title
        self.command = command
        self.output = ""
        self.seconds = 0.0

    def start(self):
        say(f"\n== {self.title}\n$ {self.shown()}")
        begin = time.monotonic()
        process = subprocess.Popen(self.command, cwd=ROOT, stdout=subprocess.PIPE, text=True)
        watchdog = threading.Timer(PROGRAM_TIMEOUT, process.kill)
        watchdog.start()
        lines = []
        for line in process.stdout:
            lines.append(line)
            sys.stdout.write(line)
            sys.stdout.flush()
        status = process.wait()
        watchdog.cancel()
        self.seconds = time.monotonic() - begin
        self.output = "".join(lines)
        if status != 0:
            sys.exit(f"{self.title} failed ({status}) after {self.seconds:.0f} s")
        say(f"({self.seconds:.0f} s)")
        return self

    def shown(self):
        """The command as one would type it in the repository's root."""
        words = [relative(w) if w.startswith(ROOT + "/") else w for w in self.command]
        if words[0] == PYTHON:
            words[0] = "python3"
        return shlex.join(words)

    def tables(self):
        """The Markdown tables it printed, each a list of lines."""
        tables, current = [], []
        for line in self.output.splitlines():
            if line.startswith("|"):
                current.append(line)
            elif current:
                tables.append(current)
                current = []
        if current:
            tables.append(current)
        return tables

    def value(self, key):
        """The text after "key: " on the first line that starts so, or None."""
        for line in self.output.splitlines():
            if line.startswith(key + ": "):
                return line[len(key) + 2:].strip()
        return None


def run_benchmarks(form, build, wavelets, meshes, foam_case):
    binary = os.path.join(build, "bin")
    sort_command = [os.path.join(binary, "NNSVolumeBenchmarkSort"),
                    "--max-cells", str(form["wavelet_cells"]), "--views", str(form["sort_views"]),
                    "--list-limit", str(form["list_limit"]), "--wavelet-dir", wavelets]
    for mesh in meshes:
        sort_command += ["--mesh", mesh]
    runs = dict(sort=Run("Sorting", sort_command).start())
    runs["memory"] = Run("Sort memory", [
        os.path.join(binary, "NNSVolumeBenchmarkSortMemory"), "--size", str(form["memory_size"]),
        "--wavelet-dir", wavelets]).start()
    runs["render"] = Run("Rendering", [
        os.path.join(binary, "NNSVolumeBenchmarkRender"), "--max-cells",
        str(form["render_max_cells"]), "--frames", str(form["render_frames"]), "--window",
        str(form["window"]), "--cpu-time", "--wavelet-dir", wavelets]).start()
    plugins = glob.glob(os.path.join(build, "lib", "paraview-*", "plugins", "NNSVolume",
                                     "NNSVolume.so"))
    if not plugins:
        sys.exit(f"no NNSVolume.so under {relative(build)}/lib: build the ParaView plugin")
    runs["paraview"] = Run("ParaView, in parallel", [
        PYTHON, os.path.join(HERE, "BenchmarkParallel.py"), "--plugin", plugins[0],
        "--extent", str(form["pv_extent"]), "--frames", str(form["pv_frames"]),
        "--ranks"] + [str(r) for r in form["pv_ranks"]]).start()
    runs["transfer"] = Run("ParaView, transfer functions", [
        "pvbatch", "--force-offscreen-rendering", os.path.join(HERE, "BenchmarkTransferFunctions.py"),
        "--plugin", plugins[0], "--mesh", os.path.join(wavelets, form["tf_wavelet"]),
        "--mesh", os.path.join(DATA, TRANSFER_MESH), "--foam", foam_case,
        "--frames", str(form["tf_frames"]), "--size",
        str(form["tf_size"])]).start()
    runs["curved"] = Run("ParaView, curved cells", [
        "pvbatch", "--force-offscreen-rendering", os.path.join(HERE, "BenchmarkCurvedCells.py"),
        "--plugin", plugins[0], "--blocks", str(form["cc_blocks"]), "--frames",
        str(form["cc_frames"]), "--size", str(form["cc_size"])]).start()
    return runs


# --- The results section -----------------------------------------------------------------

def cpu_model():
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    return "unknown CPU"


def memory_gib():
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemTotal:"):
                return int(line.split()[1]) / 2 ** 20
    return 0


def paraview_version():
    result = subprocess.run(["pvbatch", "--version"], capture_output=True, text=True)
    words = (result.stdout + result.stderr).split()
    return words[-1] if words else "unknown"


def section(form, runs, started, loads, durations):
    sort, memory, render, paraview = (runs[k] for k in ("sort", "memory", "render", "paraview"))
    sort_tables = sort.tables()
    lines = ["## Results", ""]
    if form["name"] == "quick":
        lines += ["**The quick form** (`BENCH_QUICK=1 make bench`): small wavelets and the "
                  "committed meshes only, fewer views, frames and ranks. Its figures check that "
                  "the benchmarks run; quote the full form's.", ""]
    lines += [
        f"Measured by `{'BENCH_QUICK=1 ' if form['name'] == 'quick' else ''}make bench` on "
        f"{started:%Y-%m-%d %H:%M} UTC. The benchmarks took {durations[1] / 60:.1f} minutes; "
        f"building the meshes, or finding them up to date, took {durations[0] / 60:.1f} more.",
        "",
        f"- Machine: {cpu_model()}, {os.cpu_count()} cores, {memory_gib():.0f} GiB; load "
        f"average {loads[0]:.1f} at the start and {loads[1]:.1f} at the end (the machine is "
        "shared).",
        f"- OpenGL renderer: {render.value('OpenGL renderer') or 'unknown'}, under Xvfb.",
        f"- VTK {sort.value('VTK version') or 'unknown'}, ParaView {paraview_version()}.",
        "",
        "Every ratio is NNSVolume's figure over VTK's stock path's: below 1, NNSVolume is "
        "faster or smaller.",
        "",
        "### Sorting: vtkNNSVisibilitySort / vtkCellCenterDepthSort",
        "",
        "    " + sort.shown(),
        "",
        f"Median seconds of a full traversal over {form['sort_views']} views, after a warm-up "
        "view (`NNS_LIST`: one view, and left out once it would take longer than "
        f"{form['list_limit']} s). Tetrahedralised wavelets:",
        "",
    ]
    lines += sort_tables[0] if sort_tables else ["(no table)"]
    if len(sort_tables) == 3:
        lines += ["", "Each doubling of the wavelet: time at the larger size over time at the "
                  "smaller (the target for EXACT is at most 2.3), and EXACT's growth over the "
                  "centre sort's:", ""]
        lines += sort_tables[1]
    lines += ["", "Real meshes (see [Sorting](#sorting)), whole and tetrahedralised by "
              "`vtkDataSetTriangleFilter`:", ""]
    lines += sort_tables[-1] if sort_tables else []
    lines += ["", "### Sort memory", "", "    " + memory.shown(), ""]
    lines += [memory.output.splitlines()[0] + ", in bytes per cell (the target is at most 200 "
              "bytes per cell of extra memory at a million cells):", ""]
    lines += memory.tables()[0] if memory.tables() else ["(no table)"]
    lines += ["", "### Rendering: frame time / VTK's stock mapper", "", "    " + render.shown(),
              "", f"{render.value('Clock') or 'seconds per frame'}, median of "
              f"{form['render_frames']} frames in a {form['window']} × {form['window']} window; "
              "the ratios are each of vtkNNSProjectedTetrahedraMapper's colour methods over "
              "vtkOpenGLProjectedTetrahedraMapper:", ""]
    lines += render.tables()[0] if render.tables() else ["(no table)"]
    lines += ["", "### ParaView, in parallel", "", "    " + paraview.shown(), "",
              paraview.output.splitlines()[0] + "; \"NNS Volume\" with its defaults against "
              "\"Volume\" with the projected tetrahedra mapper, seconds per frame:", ""]
    lines += paraview.tables()[0] if paraview.tables() else ["(no table)"]
    lines += transfer_section(runs["transfer"])
    curved = runs["curved"]
    lines += ["", "### ParaView, curved cells", "", "    " + curved.shown(), "",
              curved.output.splitlines()[0] + "; first frame and later frames of \"NNS Volume\" "
              "(default CurvedTolerance 0.005) and \"Volume\", then \"NNS Volume\" at each "
              "tolerance:", ""]
    for table in curved.tables():
        lines += table + [""]
    return "\n".join(lines) + "\n"


def transfer_section(transfer):
    """The transfer-function benchmark's tables, each under the line that names its mesh."""
    lines = ["", "### ParaView, transfer functions", "", "    " + transfer.shown(), "",
             transfer.output.splitlines()[0] + "; \"NNS Volume\" with its default colour method "
             "(pre-integrated) and with Williams-Max, each over \"Volume\" with the projected "
             "tetrahedra mapper:"]
    for line in transfer.output.splitlines()[1:]:
        if line.startswith("|") or line.endswith(":"):
            lines += [line] if line.startswith("|") else ["", line.replace(ROOT + "/", ""), ""]
    return lines


def write_document(path, results):
    """docs/benchmarks.md's prose down to "## Results", then the new results."""
    with open(DOC) as f:
        text = f.read()
    marker = "\n## Results\n"
    prose = text[:text.index(marker) + 1] if marker in text else text.rstrip("\n") + "\n\n"
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        f.write(prose + results)


def main(argv):
    args = parse_args(argv)
    form = QUICK if args.quick else FULL
    build = os.path.abspath(os.path.join(ROOT, args.build_dir))
    bench = os.path.join(build, "bench")
    output = args.output or (os.path.join(bench, "benchmarks-quick.md") if args.quick else DOC)
    started = datetime.datetime.now(datetime.timezone.utc)
    begin = time.monotonic()
    load = os.getloadavg()[0]
    if args.quick:
        say("BENCH_QUICK: the quick form (small wavelets, the committed meshes only, fewer "
            f"views, frames and ranks); the results go to {relative(output)}, not the docs.")
    if not os.path.isfile(os.path.join(build, "bin", "NNSVolumeBenchmarkSort")):
        sys.exit(f"no benchmark programs in {relative(build)}/bin: build first (make build)")

    say(f"== Meshes, under {relative(bench)}/meshes")
    wavelets = build_wavelets(bench, build, form["wavelet_cells"])
    meshes = [os.path.join(DATA, m) for m in COMMITTED_MESHES]
    foam_case = os.path.join(DATA, "openfoam", "flange-case", "case.foam")
    if form["large_meshes"]:
        flange = build_flange(bench)
        meshes += [flange.path, build_gmsh_part(bench).path]
        foam_case = flange.case
    mesh_seconds = time.monotonic() - begin
    if args.meshes_only:
        return

    runs = run_benchmarks(form, build, wavelets, meshes, foam_case)
    seconds = time.monotonic() - begin - mesh_seconds
    results = section(form, runs, started, (load, os.getloadavg()[0]), (mesh_seconds, seconds))
    write_document(output, results)
    say(f"\n{results}")
    say(f"Wrote {relative(output)} ({form['name']} form: the meshes {mesh_seconds / 60:.1f} "
        f"minutes, the benchmarks {seconds / 60:.1f}).")


if __name__ == "__main__":
    main(sys.argv[1:])
