"""Writes the drive + gearbox system as an SSP 1.0 package (System Structure and
Parameterization): the run-up scenario of examples/cosim/drivetrain.py with a constant load.

    python3 build/ssp.py --gearbox G.fmu --drive D.fmu --out target/ssp/Drivetrain.ssp

The archive holds SystemStructure.ssd (the system "Drivetrain": components gearbox and drive,
their connectors with units, the two connections of the loop, the default experiment),
resources/RunUp.ssv (the parameter values, bound at system level with hierarchical names
"gearbox.<variable>", "drive.<variable>") and both FMUs under resources/. Standard library
only; deterministic bytes for the same inputs (fixed timestamps).

The system carries one vendor annotation (ssc:Annotation, which SSP allows on any element and
other hosts skip): type "org.openmodelica", OMSimulator's simulation information, which names
the co-simulation master ("oms-ma", fixed step) and the communication step. OMSimulator's SSD
reader refuses a system without it ("Unable to add System"): the standard leaves the master
algorithm and its step to the host.

Every value of the parameter set is a Real, an Integer or a Boolean (the gearbox's drive mode is
its Integer parameter `drive`), the types that both hosts' readers apply: OMSimulator's reader
applies no ssv:String or ssv:Enumeration value, FMPy 0.3.32's setter knows no String either.
"""
import argparse
import pathlib
import sys
import zipfile
from xml.sax.saxutils import quoteattr

SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
# OMSimulator's annotation namespace (its schema oms.xsd names it so); its reader matches the
# element names with their prefixes, "oms:" included.
OMS_NS = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
OMS_ANNOTATION_TYPE = "org.openmodelica"

RPM = 3.141592653589793 / 30.0
SETPOINT = 500.0 * RPM           # rad/s: the drive's speed set-point
LOAD = 100.0                     # N m: constant load torque at the gearbox output
MOTOR_INERTIA = 5e-3             # kg m^2: the rotor, counted once (in the gearbox)
GEARBOX_TIME_STEP = 1e-5         # s: the gearbox's internal step, as in examples/cosim/drivetrain.py
STOP = 0.75                      # s: default experiment
STEP = 1e-3                      # s: communication step of the run-up
TORQUE_DRIVE = 2                 # the gearbox's drive code (its Integer parameter drive: 1 = speed, 2 = torque)
# relative tolerance that OMSimulator's master hands to fmi2SetupExperiment: the FMUs step with
# fixed internal steps and do not use it, but refuse 0, what OMSimulator passes when the
# annotation names none; 1e-4 is OMSimulator's own default
OMS_RELATIVE_TOLERANCE = 1e-4

# (name, kind, type, unit) per component; inputs are exactly the connected ones.
GEARBOX_CONNECTORS = [
    ("input.torque", "input", "Real", "N.m"),
    ("shaft.input.speed", "output", "Real", "rad/s"),
    ("shaft.output.speed", "output", "Real", "rad/s"),
    ("stage1.meshForce", "output", "Real", "N"),
    ("stage2.meshForce", "output", "Real", "N"),
    ("stage1.meshForceStepMax", "output", "Real", "N"),
    ("stage2.meshForceStepMax", "output", "Real", "N"),
    ("stage1.meshForceStepMean", "output", "Real", "N"),
    ("stage2.meshForceStepMean", "output", "Real", "N"),
    ("energy.damping", "output", "Real", "J"),
]
DRIVE_CONNECTORS = [
    ("shaft.speed", "input", "Real", "rad/s"),
    ("shaft.torque", "output", "Real", "N.m"),
    ("motor.current", "output", "Real", "A"),
]
CONNECTIONS = [
    ("drive", "shaft.torque", "gearbox", "input.torque"),
    ("gearbox", "shaft.input.speed", "drive", "shaft.speed"),
]
# (hierarchical name, type, value, unit): start values of the run-up.
PARAMETERS = [
    ("gearbox.drive", "Integer", TORQUE_DRIVE, None),
    ("gearbox.input.speed", "Real", 0.0, "rad/s"),
    ("gearbox.boundary.motorInertia", "Real", MOTOR_INERTIA, "kg.m2"),
    ("gearbox.energy.accounting", "Boolean", True, None),
    ("gearbox.solver.timeStep", "Real", GEARBOX_TIME_STEP, "s"),
    ("gearbox.output.loadTorque", "Real", LOAD, "N.m"),
    ("drive.speed.setpoint", "Real", SETPOINT, "rad/s"),
    ("drive.motor.inertia", "Real", MOTOR_INERTIA, "kg.m2"),
]
# name: (kg, m, s, A, rad)
UNITS = {
    "N.m": (1, 2, -2, 0, 0),
    "rad/s": (0, 0, -1, 0, 1),
    "N": (1, 1, -2, 0, 0),
    "J": (1, 2, -2, 0, 0),
    "A": (0, 0, 0, 1, 0),
    "kg.m2": (1, 2, 0, 0, 0),
    "s": (0, 0, 1, 0, 0),
}


def _value_text(ty, value):
    if ty == "Boolean":
        return "true" if value else "false"
    if ty == "Real":
        return repr(float(value))
    if ty == "Integer":
        return str(int(value))
    return str(value)


def _units_xml(indent, prefix):
    out = [f"{indent}<{prefix}:Units>"]
    for name, (kg, m, s, a, rad) in UNITS.items():
        attrs = " ".join(f'{k}="{v}"' for k, v in (("kg", kg), ("m", m), ("s", s), ("A", a), ("rad", rad)) if v)
        out.append(f"{indent}  <ssc:Unit name={quoteattr(name)}><ssc:BaseUnit {attrs}/></ssc:Unit>")
    out.append(f"{indent}</{prefix}:Units>")
    return out


def ssv_xml():
    """resources/RunUp.ssv."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<ssv:ParameterSet xmlns:ssv="{SSV_NS}" xmlns:ssc="{SSC_NS}" version="1.0" name="RunUp">',
             "  <ssv:Parameters>"]
    for name, ty, value, unit in PARAMETERS:
        u = f" unit={quoteattr(unit)}" if unit else ""
        lines.append(f"    <ssv:Parameter name={quoteattr(name)}><ssv:{ty} value={quoteattr(_value_text(ty, value))}{u}/></ssv:Parameter>")
    lines.append("  </ssv:Parameters>")
    lines += _units_xml("  ", "ssv")
    lines.append("</ssv:ParameterSet>")
    return "\n".join(lines) + "\n"


def _connectors(conns, indent):
    out = [f"{indent}<ssd:Connectors>"]
    for name, kind, ty, unit in conns:
        u = f" unit={quoteattr(unit)}" if unit else ""
        out.append(f"{indent}  <ssd:Connector name={quoteattr(name)} kind={quoteattr(kind)}><ssc:{ty}{u}/></ssd:Connector>")
    out.append(f"{indent}</ssd:Connectors>")
    return out


def _oms_annotation(indent):
    """The system's ssd:Annotations: OMSimulator's fixed-step master with the communication step
    (s) and the relative tolerance it passes to the FMUs."""
    return [f"{indent}<ssd:Annotations>",
            f'{indent}  <ssc:Annotation type="{OMS_ANNOTATION_TYPE}">',
            f'{indent}    <oms:Annotations xmlns:oms="{OMS_NS}">',
            f"{indent}      <oms:SimulationInformation>",
            f'{indent}        <oms:FixedStepMaster description="oms-ma" stepSize="{STEP!r}" '
            f'relativeTolerance="{OMS_RELATIVE_TOLERANCE!r}"/>',
            f"{indent}      </oms:SimulationInformation>",
            f"{indent}    </oms:Annotations>",
            f"{indent}  </ssc:Annotation>",
            f"{indent}</ssd:Annotations>"]


def ssd_xml(gearbox_name, drive_name):
    """SystemStructure.ssd."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<ssd:SystemStructureDescription xmlns:ssd="{SSD_NS}" xmlns:ssc="{SSC_NS}" version="1.0" name="Drivetrain"',
             '    description="DC motor drive with PI speed control driving the two-stage spur gear transmission: '
             'run-up from rest to 500 rpm against a constant 100 N m load" generationTool="build/ssp.py">',
             '  <ssd:System name="Drivetrain">',
             "    <ssd:ParameterBindings>",
             '      <ssd:ParameterBinding source="resources/RunUp.ssv"/>',
             "    </ssd:ParameterBindings>",
             "    <ssd:Elements>"]
    for comp, source, conns in (("drive", drive_name, DRIVE_CONNECTORS), ("gearbox", gearbox_name, GEARBOX_CONNECTORS)):
        lines.append(f'      <ssd:Component name="{comp}" type="application/x-fmu-sharedlibrary" source="resources/{source}">')
        lines += _connectors(conns, "        ")
        lines.append("      </ssd:Component>")
    lines.append("    </ssd:Elements>")
    lines.append("    <ssd:Connections>")
    for se, sc, ee, ec in CONNECTIONS:
        lines.append(f"      <ssd:Connection startElement={quoteattr(se)} startConnector={quoteattr(sc)} "
                     f"endElement={quoteattr(ee)} endConnector={quoteattr(ec)}/>")
    lines.append("    </ssd:Connections>")
    lines += _oms_annotation("    ")
    lines.append("  </ssd:System>")
    lines += _units_xml("  ", "ssd")
    lines.append(f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{STOP!r}"/>')
    lines.append("</ssd:SystemStructureDescription>")
    return "\n".join(lines) + "\n"


def write_ssp(gearbox_fmu, drive_fmu, out):
    gearbox_fmu, drive_fmu, out = pathlib.Path(gearbox_fmu), pathlib.Path(drive_fmu), pathlib.Path(out)
    for p, what in ((gearbox_fmu, "--gearbox"), (drive_fmu, "--drive")):
        if not p.is_file():
            raise SystemExit(f"build/ssp.py: {what} {str(p)!r}: no such file (build the FMUs first: bash build/fmu.sh)")
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(".ssp.part")
    entries = [("SystemStructure.ssd", ssd_xml("TwoStageGearbox.fmu", "DcMotorDrive.fmu").encode()),
               ("resources/RunUp.ssv", ssv_xml().encode()),
               ("resources/DcMotorDrive.fmu", drive_fmu.read_bytes()),
               ("resources/TwoStageGearbox.fmu", gearbox_fmu.read_bytes())]
    with zipfile.ZipFile(tmp, "w") as z:
        for name, data in entries:
            info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
            # the FMUs are archives already: stored; the XML deflated
            info.compress_type = zipfile.ZIP_STORED if name.endswith(".fmu") else zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            z.writestr(info, data)
    tmp.replace(out)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--gearbox", required=True, help="TwoStageGearbox.fmu")
    ap.add_argument("--drive", required=True, help="DcMotorDrive.fmu")
    ap.add_argument("--out", required=True, help="the .ssp to write")
    a = ap.parse_args(argv)
    print(write_ssp(a.gearbox, a.drive, a.out))


if __name__ == "__main__":
    sys.exit(main())
