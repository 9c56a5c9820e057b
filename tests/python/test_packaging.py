"""What ships in both FMUs: the packed linux64 libraries need nothing newer than glibc 2.17
(manylinux2014: RHEL 7/8, Ubuntu 16.04 and later, most cluster nodes), read from their versioned
dynamic symbols (`objdump -T`), and carry no debug information (no .debug_* section)."""
import re
import subprocess
import zipfile

import pytest

FLOOR = (2, 17)


def _library(fmu, tmp_path):
    with zipfile.ZipFile(fmu) as z:
        names = [n for n in z.namelist() if n.startswith("binaries/linux64/")]
        assert len(names) == 1, names
        out = tmp_path / names[0].rsplit("/", 1)[1]
        out.write_bytes(z.read(names[0]))
    return out


def glibc_versions(so):
    """{(major, minor): [objdump -T lines]} of the GLIBC_x.y versions the library needs."""
    text = subprocess.run(["objdump", "-T", str(so)], check=True, capture_output=True, text=True).stdout
    found = {}
    for line in text.splitlines():
        for m in re.finditer(r"GLIBC_(\d+)\.(\d+)(?:\.(\d+))?", line):
            found.setdefault((int(m.group(1)), int(m.group(2))), []).append(line.strip())
    return found


@pytest.mark.parametrize("which", ["gearbox", "drive"])
def test_packed_library_needs_at_most_glibc_2_17(which, fmu_path, drive_fmu_path, tmp_path):
    so = _library(fmu_path if which == "gearbox" else drive_fmu_path, tmp_path)
    found = glibc_versions(so)
    assert found, "no versioned glibc symbol found: objdump output not understood"
    top = max(found)
    print(f"{so.name}: highest glibc version needed GLIBC_{top[0]}.{top[1]}:", *found[top][:3], sep="\n  ")
    assert top <= FLOOR, f"{so.name} needs GLIBC_{top[0]}.{top[1]} (floor {FLOOR[0]}.{FLOOR[1]}): " + "; ".join(found[top][:3])


def test_the_version_reader_sees_a_new_glibc():
    # the host's own C library defines symbols of its newest version: the reader finds it
    import ctypes.util
    import glob
    libc = sorted(glob.glob("/lib/x86_64-linux-gnu/libc.so.6") + glob.glob("/usr/lib64/libc.so.6"))
    if not libc:
        pytest.skip(f"no libc.so.6 at the usual places ({ctypes.util.find_library('c')})")
    assert max(glibc_versions(libc[0])) > FLOOR


@pytest.mark.parametrize("which", ["gearbox", "drive"])
def test_packed_library_has_no_debug_information(which, fmu_path, drive_fmu_path, tmp_path):
    so = _library(fmu_path if which == "gearbox" else drive_fmu_path, tmp_path)
    text = subprocess.run(["objdump", "-h", str(so)], check=True, capture_output=True, text=True).stdout
    sections = [l.split()[1] for l in text.splitlines() if re.match(r"\s+\d+\s+\.", l)]
    assert ".text" in sections, sections
    debug = [s for s in sections if s.startswith(".debug") or s.startswith(".zdebug")]
    print(f"{so.name}: {so.stat().st_size} bytes, sections {len(sections)}, debug {debug}")
    assert debug == [], f"{so.name} carries debug sections {debug}"
