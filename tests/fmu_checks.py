"""Checks shared by the FMU tests (imported by them; pytest puts this folder on sys.path)."""
import numpy as np
import pytest

from moorcosim.orchestrator.fmu_hosts import FmpyHost, FmuStepError


def bad_parameters_are_discarded(fmu_path, parameters, outputs, capfd, step_s=0.1) -> str:
    """Instantiate with bad ``parameters``: the outputs stay finite, the first step returns
    fmi2Discard; returns what the FMU logged."""
    host = FmpyHost(fmu_path, parameters)
    try:
        assert np.all(np.isfinite(host.get_real(outputs)))
        with pytest.raises(FmuStepError, match="status 2"):
            host.step(step_s)
    finally:
        host.close()
    return capfd.readouterr().out


def outputs_in_initialization_mode(fmu_path, parameters, outputs):
    """(outputs read in initialization mode after setting ``parameters``, the same outputs after
    leaving it), through FMPy's raw calls, as a master that exchanges values during
    initialization (libcosim) reads them."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(fmu_path))
    refs = {v.name: v for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmu_path)),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="init_check")
    fmu.instantiate()
    try:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        for name, value in parameters.items():
            setter = {"Real": fmu.setReal, "Integer": fmu.setInteger, "Boolean": fmu.setBoolean,
                      "String": fmu.setString}[refs[name].type]
            setter([refs[name].valueReference], [value])
        during = np.array(fmu.getReal([refs[n].valueReference for n in outputs]))
        fmu.exitInitializationMode()
        after = np.array(fmu.getReal([refs[n].valueReference for n in outputs]))
    finally:
        fmu.terminate()
        fmu.freeInstance()
    return during, after
