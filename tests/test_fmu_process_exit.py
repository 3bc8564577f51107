"""A process that hosts several MooringLine.fmu instances in FMPy exits cleanly.

Regression: with scipy.optimize no longer imported by the line's physics, such a process aborted at
exit in about 4 runs out of 10 ("corrupted double-linked list", after every instance was freed);
one instance never did. The cause was not found (docs/fmu-reuse.md); the import is back, which
made this setup exit cleanly in 30 runs of 30, while a process that had imported part of the
package before loading its four instances still aborted in 1 run of 6. Six runs: a 40 % abort rate
passes all six with probability 0.6^6 = 5 %. Opt-in (``-m slow``) while the cause is open: a rare
abort must not fail unrelated work.
"""
import subprocess
import sys

import pytest

_TWO_LINES = r"""
import sys, tempfile
import fmpy
from fmpy.fmi2 import FMU2Slave
path = sys.argv[1]
md = fmpy.read_model_description(path)
mode = {v.name: v.valueReference for v in md.modelVariables}["mode"]
instances = []
for i in range(2):
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(path, tempfile.mkdtemp()),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=f"line{i}")
    fmu.instantiate(loggingOn=False)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setString([mode], ["dynamic"])
    fmu.exitInitializationMode()
    instances.append(fmu)
for k in range(10):
    for fmu in instances:
        fmu.doStep(currentCommunicationPoint=0.1 * k, communicationStepSize=0.1)
for fmu in instances:
    fmu.terminate()
    fmu.freeInstance()
print("done")
"""


@pytest.mark.slow
def test_a_process_with_two_line_fmus_exits_cleanly_six_times_in_a_row(fmu_dir):
    codes = []
    for _ in range(6):
        done = subprocess.run([sys.executable, "-c", _TWO_LINES, str(fmu_dir / "MooringLine.fmu")],
                              capture_output=True, text=True)
        assert "done" in done.stdout, done.stderr[-2000:]
        codes.append(done.returncode)
    assert codes == [0] * 6, f"exit codes {codes} (-6: abort)"
