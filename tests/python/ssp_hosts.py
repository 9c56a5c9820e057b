"""The drive + gearbox SSP (build/ssp.py) in its two hosts, each through its own SSP reader as
it is: FMPy's runner (fmpy.ssp.simulation.simulate_ssp) and OMSimulator's (oms_importFile, the
reader behind its command line `OMSimulator Drivetrain.ssp`). Both return the run as arrays
keyed "<component>.<variable>", with "time" the end of each communication step (s).

What the two readers apply from a parameter set (ssv), read in their sources and tried:

- OMSimulator's reader applies ssv:Real, ssv:Integer and ssv:Boolean values (its setter for an
  Integer also serves an FMU's Enumeration variables); ssv:String and ssv:Enumeration values
  are logged "Failed to import ssv:Parameter:Unknown ParameterBinding-type" and dropped.
- FMPy 0.3.32's start-value setter knows Real, Integer (and Enumeration variables by their
  integer value) and Boolean; a String stops it with "Unsupported type: String", and it takes
  every Boolean literal, "false" too, as true.

So the file's set holds Real, Integer and Boolean values only, and every Boolean is "true"
(`readable_by_both`); the gearbox's drive mode is its Integer parameter `drive`.
"""
import ctypes
import pathlib
import zipfile

import numpy as np
from lxml import etree

SSV_NS = {"ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
# the ssv value types that both readers apply
BOTH_APPLY = ("Real", "Integer", "Boolean")


def ssv_parameters(ssp_path, ssv_name="resources/RunUp.ssv"):
    """The package's parameter set: {hierarchical name: (ssv type, value text)}."""
    with zipfile.ZipFile(ssp_path) as z:
        root = etree.fromstring(z.read(ssv_name))
    out = {}
    for p in root.iterfind("ssv:Parameters/ssv:Parameter", SSV_NS):
        (value,) = list(p)
        out[p.get("name")] = (etree.QName(value).localname, value.get("value"))
    return out


def readable_by_both(parameters):
    """The parameters (ssv_parameters) that one of the two readers would not apply as written:
    [(name, type, value, why)]; empty when both apply every value."""
    bad = []
    for name, (ty, value) in parameters.items():
        if ty not in BOTH_APPLY:
            bad.append((name, ty, value, "neither OMSimulator's reader nor FMPy 0.3.32's setter applies it"))
        elif ty == "Boolean" and value not in ("true", "1"):
            bad.append((name, ty, value, "FMPy 0.3.32 sets every Boolean literal as true"))
    return bad


def run_fmpy(ssp_path, stop, step):
    """FMPy's SSP runner as it is, with the package's parameter set; FMPy labels each row with
    its step's start time, shifted here to the end. Returns the rows as arrays."""
    from fmpy.ssp import simulation
    from fmpy.ssp.ssd import read_ssd
    ps = read_ssd(ssp_path).system.parameterBindings[0].parameterValues[0]
    r = simulation.simulate_ssp(ssp_path, stop_time=stop, step_size=step, parameter_set=ps)
    out = {k: np.asarray(r[k]) for k in r.dtype.names}
    out["time"] = out["time"] + step
    return out


def omsimulator_capi():
    """OMSimulator's C library, loaded by its Python package (3.0.x), with the argument types of
    the calls made here. Raises ImportError where the package is not installed."""
    from OMSimulator import Capi
    lib = Capi.obj
    c_str, c_dbl = ctypes.c_char_p, ctypes.c_double
    for name, args in (("oms_importFile", [c_str, ctypes.POINTER(c_str)]),
                       ("oms_getFixedStepSize", [c_str, ctypes.POINTER(c_dbl)]),
                       ("oms_getStopTime", [c_str, ctypes.POINTER(c_dbl)]),
                       ("oms_getSystemType", [c_str, ctypes.POINTER(ctypes.c_int)]),
                       ("oms_getReal", [c_str, ctypes.POINTER(c_dbl)]),
                       ("oms_getInteger", [c_str, ctypes.POINTER(ctypes.c_int)]),
                       ("oms_setResultFile", [c_str, c_str, ctypes.c_int]),
                       ("oms_setTempDirectory", [c_str]),
                       ("oms_instantiate", [c_str]), ("oms_initialize", [c_str]),
                       ("oms_stepUntil", [c_str, c_dbl]),
                       ("oms_terminate", [c_str]), ("oms_delete", [c_str])):
        f = getattr(lib, name)
        f.argtypes, f.restype = args, ctypes.c_int
    return lib


def _call(lib, name, *args):
    """Calls lib.name with str arguments as UTF-8; raises with the call on a status other than ok (0)."""
    status = getattr(lib, name)(*(a.encode() if isinstance(a, str) else a for a in args))
    if status != 0:
        raise RuntimeError(f"OMSimulator: {name}{tuple(a for a in args if isinstance(a, (str, float)))} "
                           f"returned status {status}")


def run_omsimulator(ssp_path, signals, workdir, until=None, integers=()):
    """Imports the SSP with OMSimulator's reader and runs it as the file says, setting nothing:
    to the stop time of its default experiment (or to `until`, s) in steps of its communication
    step. Returns the signals ("gearbox.x", Real) after every step, the Integer variables
    `integers` ("gearbox.drive") after initialisation, and "stepSize" (s), "stopTime" (s) and
    "systemType" (OMSimulator's code; 1 = weakly coupled co-simulation) as OMSimulator read them."""
    lib = omsimulator_capi()
    workdir = pathlib.Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    _call(lib, "oms_setTempDirectory", str(workdir))
    cref = ctypes.c_char_p()
    _call(lib, "oms_importFile", str(ssp_path), ctypes.byref(cref))
    model = cref.value.decode()
    try:
        with zipfile.ZipFile(ssp_path) as z:
            system = etree.fromstring(z.read("SystemStructure.ssd")).find("{*}System").get("name")
        root = f"{model}.{system}"
        step, stop, kind = ctypes.c_double(), ctypes.c_double(), ctypes.c_int()
        _call(lib, "oms_getFixedStepSize", root, ctypes.byref(step))
        _call(lib, "oms_getSystemType", root, ctypes.byref(kind))
        _call(lib, "oms_getStopTime", model, ctypes.byref(stop))
        _call(lib, "oms_setResultFile", model, "", 1)
        _call(lib, "oms_instantiate", model)
        _call(lib, "oms_initialize", model)
        out = {}
        number = ctypes.c_int()
        for k in integers:
            _call(lib, "oms_getInteger", f"{root}.{k}", ctypes.byref(number))
            out[k] = number.value
        n = int(round((stop.value if until is None else until) / step.value))
        out.update({k: np.empty(n) for k in ["time", *signals]})
        value = ctypes.c_double()
        for i in range(n):
            t = (i + 1) * step.value
            _call(lib, "oms_stepUntil", model, t)
            out["time"][i] = t
            for k in signals:
                _call(lib, "oms_getReal", f"{root}.{k}", ctypes.byref(value))
                out[k][i] = value.value
        out.update(stepSize=step.value, stopTime=stop.value, systemType=kind.value)
        return out
    finally:
        lib.oms_terminate(model.encode())
        lib.oms_delete(model.encode())
