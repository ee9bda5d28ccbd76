""""NNS Volume" in parallel and client-server ParaView, against one builtin process.

Usage: python3 TestNNSVolumeParallel.py mpi|client-server NNSVolume.so OUTPUT_DIR

Renders NNSParallelScene.py (a thresholded wavelet shell: no rank's piece is convex) with
pvbatch on one rank, then
- mpi: with `mpiexec -n 2 pvbatch` (loopback: shared memory and self only);
- client-server: with a pvserver on localhost (a free port) and a pvpython client that
  connects, loads the plugin on both sides, renders on the server and saves a screenshot;
and requires the same picture: 8-bit RMS difference below 1.5 and at most 0.2 % of the
pixels differing by more than 12 (the composited pieces may round differently, the
order of the cells must not differ).
"""
import os
import socket
import subprocess
import sys
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

MODE, PLUGIN, OUTPUT = sys.argv[1], sys.argv[2], sys.argv[3]
SCENE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "NNSParallelScene.py")
MPIEXEC = ["mpiexec", "--allow-run-as-root", "--mca", "btl", "self,vader"]
TIMEOUT = 240


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def run(command):
    process = subprocess.run(command, capture_output=True, text=True, timeout=TIMEOUT)
    if process.returncode != 0:
        fail("%s exited with %d:\n%s%s" % (" ".join(command), process.returncode,
                                           process.stdout, process.stderr))
    return process.stdout


def read_png(path):
    if not os.path.exists(path):
        fail("%s was not written" % path)
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    width, height, _ = reader.GetOutput().GetDimensions()
    pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())
    return pixels.reshape(height, width, -1)[:, :, :3].astype(float)


def free_port():
    with socket.socket() as probe:
        probe.bind(("localhost", 0))
        return probe.getsockname()[1]


def render_client_server(output):
    """A pvserver on a free port, a pvpython client of it; the port is tried again if the
    server could not listen on it (taken between the probe and the server's start)."""
    for _attempt in range(3):
        port = free_port()
        server = subprocess.Popen(
            ["pvserver", "--force-offscreen-rendering", "--server-port=%d" % port],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        try:
            log = []
            deadline = time.monotonic() + 60
            while time.monotonic() < deadline:
                line = server.stdout.readline()
                if not line:
                    break
                log.append(line)
                if "Accepting connection" in line:
                    break
            if not log or "Accepting connection" not in log[-1]:
                server.wait(timeout=30)
                continue
            run(["pvpython", "--force-offscreen-rendering", SCENE, PLUGIN, output,
                 "--connect", str(port)])
            server.wait(timeout=60)  # the server exits when its client disconnects
            return
        finally:
            if server.poll() is None:
                server.kill()
                server.wait()
    fail("pvserver did not start listening:\n" + "".join(log))


one = os.path.join(OUTPUT, "NNSVolumeParallel-1.png")
run(MPIEXEC + ["-n", "1", "pvbatch", "--force-offscreen-rendering", SCENE, PLUGIN, one])
other = os.path.join(OUTPUT, "NNSVolumeParallel-%s.png" % MODE)
if MODE == "mpi":
    run(MPIEXEC + ["-n", "2", "pvbatch", "--force-offscreen-rendering", SCENE, PLUGIN, other])
elif MODE == "client-server":
    render_client_server(other)
else:
    fail("unknown mode %r" % MODE)

a, b = read_png(one), read_png(other)
if a.shape != b.shape:
    fail("the pictures are %s and %s" % (a.shape, b.shape))
coverage = (a.sum(axis=2) > 3).mean()
difference = np.abs(a - b)
rms = float(np.sqrt((difference ** 2).mean()))
differing = float((difference.max(axis=2) > 12).mean())
print("%s: %.3f of the pixels lit; against 1 rank: RMS %.2f / 255, max %d, %.4f of the pixels "
      "off by more than 12" % (MODE, coverage, rms, difference.max(), differing))
if coverage < 0.2:
    fail("the picture is (nearly) empty")
if rms > 1.5 or differing > 0.002:
    fail("the %s picture differs from the 1-rank one" % MODE)
print("OK")
